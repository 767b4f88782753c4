// Input without a window: evdev touch decoded from a pipe of input_event records, the
// Polhemus tracker over a pseudo-terminal, input logs and their replay, the input -> pose
// mapping, the PNG writer.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "platform/input/input_control.h"
#include "platform/input/input_log.h"
#include "platform/input/input_touch.h"
#include "platform/input/input_tracker.h"
#include "shizuku/scene.h"
#include "shizuku/world.h"

namespace shizuku {
namespace test_input {
namespace {

std::string TempPath(const char* name) {
  const char* dir = getenv("TMPDIR");
  std::string p = dir != nullptr && dir[0] != 0 ? dir : "/tmp";
  p += "/shizuku_test_";
  p += std::to_string(getpid());
  p += "_";
  p += name;
  return p;
}

// ---- Touch: protocol B through a pipe ----------------------------------------------------------

struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() { EXPECT_EQ(pipe(fd), 0); }
  ~Pipe() {
    if (fd[0] >= 0) close(fd[0]);
    if (fd[1] >= 0) close(fd[1]);
  }
  void Event(uint16_t type, uint16_t code, int32_t value) {
    struct input_event ev;
    memset(&ev, 0, sizeof ev);
    ev.type = type;
    ev.code = code;
    ev.value = value;
    ASSERT_EQ(write(fd[1], &ev, sizeof ev), static_cast<ssize_t>(sizeof ev));
  }
  void Syn() { Event(EV_SYN, SYN_REPORT, 0); }
};

struct Frames {
  std::vector<TouchFrame> all;
  static void On(void* user, const TouchFrame& f) { static_cast<Frames*>(user)->all.push_back(f); }
};

// Reads everything in the pipe, `chunk` bytes at a time (records split across reads).
void Drain(Pipe* p, TouchDecoder* d, Frames* frames, size_t chunk) {
  close(p->fd[1]);
  p->fd[1] = -1;
  unsigned char buf[256];
  for (;;) {
    const ssize_t n = read(p->fd[0], buf, chunk < sizeof buf ? chunk : sizeof buf);
    if (n <= 0) break;
    TouchDecoder_Feed(d, buf, static_cast<size_t>(n), Frames::On, frames);
  }
}

TEST(Touch, DecodesOneFingerFromAPipeWhateverTheReadSize) {
  for (size_t chunk : {sizeof(struct input_event), size_t{1}, size_t{7}, size_t{200}}) {
    Pipe p;
    p.Event(EV_ABS, ABS_MT_SLOT, 0);
    p.Event(EV_ABS, ABS_MT_TRACKING_ID, 42);
    p.Event(EV_ABS, ABS_MT_POSITION_X, 100);
    p.Event(EV_ABS, ABS_MT_POSITION_Y, 200);
    p.Event(EV_KEY, BTN_TOUCH, 1);
    p.Syn();
    p.Event(EV_ABS, ABS_MT_POSITION_X, 150);  // only changes are sent
    p.Syn();
    p.Event(EV_ABS, ABS_MT_TRACKING_ID, -1);
    p.Syn();
    TouchDecoder d;
    TouchDecoder_Init(&d);
    Frames f;
    Drain(&p, &d, &f, chunk);
    ASSERT_EQ(f.all.size(), 3u) << "chunk " << chunk;
    EXPECT_EQ(f.all[0].active, 1);
    EXPECT_EQ(f.all[0].slots[0].id, 42);
    EXPECT_EQ(f.all[0].slots[0].x, 100);
    EXPECT_EQ(f.all[0].slots[0].y, 200);
    EXPECT_EQ(f.all[1].slots[0].x, 150);
    EXPECT_EQ(f.all[1].slots[0].y, 200);  // kept from the earlier frame
    EXPECT_EQ(f.all[2].active, 0);
    EXPECT_EQ(d.partial_bytes, 0u);
  }
}

TEST(Touch, TwoFingersTwistAndOneFingerDrags) {
  Pipe p;
  // Finger A down at (100, 500), moves right.
  p.Event(EV_ABS, ABS_MT_SLOT, 0);
  p.Event(EV_ABS, ABS_MT_TRACKING_ID, 1);
  p.Event(EV_ABS, ABS_MT_POSITION_X, 100);
  p.Event(EV_ABS, ABS_MT_POSITION_Y, 500);
  p.Syn();
  p.Event(EV_ABS, ABS_MT_POSITION_X, 300);
  p.Syn();
  // Finger B at (500, 500): the drag ends, a twist starts.
  p.Event(EV_ABS, ABS_MT_SLOT, 1);
  p.Event(EV_ABS, ABS_MT_TRACKING_ID, 2);
  p.Event(EV_ABS, ABS_MT_POSITION_X, 500);
  p.Event(EV_ABS, ABS_MT_POSITION_Y, 500);
  p.Syn();
  // B turns 30 degrees counter-clockwise (as seen, y down) about A.
  const double a = 30 * 3.14159265358979 / 180;
  p.Event(EV_ABS, ABS_MT_POSITION_X, static_cast<int32_t>(std::lround(300 + 200 * std::cos(a))));
  p.Event(EV_ABS, ABS_MT_POSITION_Y, static_cast<int32_t>(std::lround(500 - 200 * std::sin(a))));
  p.Syn();
  // Both up.
  p.Event(EV_ABS, ABS_MT_TRACKING_ID, -1);
  p.Event(EV_ABS, ABS_MT_SLOT, 0);
  p.Event(EV_ABS, ABS_MT_TRACKING_ID, -1);
  p.Syn();
  TouchDecoder d;
  TouchDecoder_Init(&d);
  Frames f;
  Drain(&p, &d, &f, 64);
  ASSERT_EQ(f.all.size(), 5u);
  TouchGesture g;
  TouchGesture_Init(&g, TouchAxes{0, 1000, 0, 1000});
  std::vector<TouchAction> acts;
  for (const TouchFrame& fr : f.all) {
    TouchAction out[4];
    const int n = TouchGesture_Update(&g, fr, out);
    for (int i = 0; i < n; ++i) acts.push_back(out[i]);
  }
  ASSERT_EQ(acts.size(), 4u);
  EXPECT_EQ(acts[0].type, TouchActionType::kPress);
  EXPECT_DOUBLE_EQ(acts[0].x, 0.1);
  EXPECT_DOUBLE_EQ(acts[0].y, 0.5);
  EXPECT_EQ(acts[1].type, TouchActionType::kMove);
  EXPECT_DOUBLE_EQ(acts[1].x, 0.3);
  EXPECT_EQ(acts[2].type, TouchActionType::kRelease);
  EXPECT_EQ(acts[3].type, TouchActionType::kTwist);
  EXPECT_NEAR(acts[3].twist_deg, 30.0, 0.5);
}

TEST(Touch, AThirdFingerStartsANewTwistInsteadOfJumping) {
  // Fingers in slots 1 and 2 twist; a finger landing in slot 0 (which the first two active
  // slots would now name) must not read as a turn of the line 1-0.
  TouchGesture g;
  TouchGesture_Init(&g, TouchAxes{0, 1000, 0, 1000});
  TouchFrame f{};
  auto put = [&](int slot, int id, int x, int y) { f.slots[slot] = TouchContact{true, id, x, y}; };
  auto count = [&]() {
    f.active = 0;
    for (const TouchContact& c : f.slots) f.active += c.active;
  };
  TouchAction out[4];
  put(1, 11, 300, 500);
  put(2, 12, 700, 500);
  count();
  TouchGesture_Update(&g, f, out);  // the twist starts
  put(0, 13, 500, 100);             // a third finger, nothing moves
  count();
  int n = TouchGesture_Update(&g, f, out);
  for (int i = 0; i < n; ++i) EXPECT_NE(out[i].type, TouchActionType::kTwist);
  // The first pair keeps twisting: finger 2 turns 20 degrees about finger 1.
  const double a = 20 * 3.14159265358979 / 180;
  put(2, 12, static_cast<int>(std::lround(300 + 400 * std::cos(a))),
      static_cast<int>(std::lround(500 - 400 * std::sin(a))));
  n = TouchGesture_Update(&g, f, out);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(out[0].type, TouchActionType::kTwist);
  EXPECT_NEAR(out[0].twist_deg, 20.0, 0.3);
  // Finger 1 lifts and a new finger takes its slot: a new pair, no jump.
  put(1, 14, 900, 900);
  n = TouchGesture_Update(&g, f, out);
  for (int i = 0; i < n; ++i) EXPECT_NE(out[i].type, TouchActionType::kTwist);
}

TEST(Touch, GarbageBytesAndAnUnpluggedDeviceAreSurvived) {
  // Random records (any type, code and value) and a torn last record: the decoder keeps its
  // slots in range and never crashes; the gesture sees only sane frames.
  TouchDecoder d;
  TouchDecoder_Init(&d);
  TouchGesture g;
  TouchGesture_Init(&g, TouchAxes{0, 4095, 0, 4095});
  uint32_t x = 12345;
  auto next = [&x]() {
    x ^= x << 13, x ^= x >> 17, x ^= x << 5;
    return x;
  };
  std::vector<unsigned char> bytes(sizeof(struct input_event) * 4000 + 5);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(next());
  // Every fourth record is EV_ABS with a multitouch code, so that slots really change, and
  // every eighth a SYN_REPORT, so that frames complete.
  for (size_t r = 0; r < 4000; ++r) {
    struct input_event ev;
    memcpy(&ev, &bytes[r * sizeof ev], sizeof ev);
    if (r % 4 == 0) {
      // Slot changes into the kept range and out of it, contacts starting and ending,
      // positions: the events that change state.
      static const uint16_t kCodes[] = {ABS_MT_SLOT, ABS_MT_TRACKING_ID, ABS_MT_POSITION_X,
                                        ABS_MT_POSITION_Y};
      ev.type = EV_ABS;
      ev.code = kCodes[next() % 4];
      if (ev.code == ABS_MT_SLOT) ev.value = static_cast<int32_t>(next() % 12);
      if (ev.code == ABS_MT_TRACKING_ID) ev.value = static_cast<int32_t>(next() % 4) - 1;
    } else if (r % 8 == 7) {
      ev.type = EV_SYN;
      ev.code = SYN_REPORT;
    }
    memcpy(&bytes[r * sizeof ev], &ev, sizeof ev);
  }
  struct Check {
    TouchGesture* g;
    int frames = 0;
    int most_down = 0;
    static void On(void* user, const TouchFrame& f) {
      Check* c = static_cast<Check*>(user);
      ++c->frames;
      if (f.active > c->most_down) c->most_down = f.active;
      EXPECT_GE(f.active, 0);
      EXPECT_LE(f.active, kTouchSlots);
      TouchAction out[4];
      const int n = TouchGesture_Update(c->g, f, out);
      EXPECT_LE(n, 3);
      for (int i = 0; i < n; ++i) EXPECT_TRUE(std::isfinite(out[i].twist_deg));
    }
  } check{&g};
  TouchDecoder_Feed(&d, bytes.data(), bytes.size(), Check::On, &check);
  EXPECT_EQ(d.events, 4000u);
  EXPECT_EQ(d.partial_bytes, 5u);  // the torn record waits for its rest
  EXPECT_GT(check.frames, 100);
  EXPECT_GE(check.most_down, 2);  // the garbage really put fingers down (and twisted them)
  EXPECT_GT(d.bad_slots, 0u);
  // The device through TouchDevice_Poll: records, then the writer goes away (unplugged).
  Pipe p;
  TouchDevice t{};
  t.fd = p.fd[0];
  p.fd[0] = -1;
  fcntl(t.fd, F_SETFL, O_NONBLOCK);
  TouchDecoder_Init(&t.decoder);
  Frames frames;
  EXPECT_TRUE(TouchDevice_Poll(&t, Frames::On, &frames));  // nothing yet: still there
  p.Event(EV_ABS, ABS_MT_TRACKING_ID, 3);
  p.Event(EV_ABS, ABS_MT_POSITION_X, 40);
  p.Syn();
  EXPECT_TRUE(TouchDevice_Poll(&t, Frames::On, &frames));
  ASSERT_EQ(frames.all.size(), 1u);
  EXPECT_EQ(frames.all[0].slots[0].x, 40);
  close(p.fd[1]);
  p.fd[1] = -1;
  EXPECT_FALSE(TouchDevice_Poll(&t, Frames::On, &frames));  // gone
  EXPECT_EQ(t.fd, -1);
  EXPECT_FALSE(TouchDevice_Poll(&t, Frames::On, &frames));  // and stays gone, quietly
}

TEST(Touch, AfterADropTheDevicesStateReplacesWhatWasLost) {
  // A finger is down; during a drop it lifts and another lands in slot 2. Without the
  // device's state the first would stay down for ever; the resync puts it right.
  TouchDecoder d;
  TouchDecoder_Init(&d);
  TouchDecoder_Event(&d, EV_ABS, ABS_MT_TRACKING_ID, 5);
  TouchDecoder_Event(&d, EV_ABS, ABS_MT_POSITION_X, 10);
  EXPECT_TRUE(TouchDecoder_Event(&d, EV_SYN, SYN_REPORT, 0));
  TouchDecoder_Event(&d, EV_SYN, SYN_DROPPED, 0);
  EXPECT_FALSE(TouchDecoder_Event(&d, EV_SYN, SYN_REPORT, 0));
  EXPECT_TRUE(d.needs_resync);
  EXPECT_EQ(d.frame.active, 1);  // stale: the lift was lost
  int32_t ids[kTouchSlots], xs[kTouchSlots], ys[kTouchSlots];
  for (int i = 0; i < kTouchSlots; ++i) ids[i] = -1, xs[i] = ys[i] = 0;
  ids[2] = 9, xs[2] = 300, ys[2] = 400;
  TouchDecoder_Resync(&d, ids, xs, ys, 2);
  EXPECT_FALSE(d.needs_resync);
  EXPECT_EQ(d.frame.active, 1);
  EXPECT_FALSE(d.frame.slots[0].active);
  EXPECT_TRUE(d.frame.slots[2].active);
  EXPECT_EQ(d.frame.slots[2].x, 300);
  // Later changes apply to the resynced state, in the slot the device said is current.
  TouchDecoder_Event(&d, EV_ABS, ABS_MT_POSITION_X, 310);
  EXPECT_TRUE(TouchDecoder_Event(&d, EV_SYN, SYN_REPORT, 0));
  EXPECT_EQ(d.frame.slots[2].x, 310);
  // Through TouchDevice_Poll on a pipe: the device cannot be asked; nothing breaks.
  Pipe p;
  TouchDevice t{};
  t.fd = p.fd[0];
  p.fd[0] = -1;
  fcntl(t.fd, F_SETFL, O_NONBLOCK);
  TouchDecoder_Init(&t.decoder);
  p.Event(EV_ABS, ABS_MT_TRACKING_ID, 1);
  p.Syn();
  p.Event(EV_SYN, SYN_DROPPED, 0);
  p.Syn();
  Frames frames;
  EXPECT_TRUE(TouchDevice_Poll(&t, Frames::On, &frames));
  EXPECT_FALSE(t.decoder.needs_resync);
  EXPECT_EQ(t.resyncs, 0u);
  EXPECT_EQ(frames.all.size(), 1u);
  TouchDevice_Close(&t);
}

TEST(Touch, SynDroppedDiscardsUntilTheNextReport) {
  TouchDecoder d;
  TouchDecoder_Init(&d);
  EXPECT_FALSE(TouchDecoder_Event(&d, EV_ABS, ABS_MT_TRACKING_ID, 5));
  EXPECT_FALSE(TouchDecoder_Event(&d, EV_ABS, ABS_MT_POSITION_X, 10));
  EXPECT_TRUE(TouchDecoder_Event(&d, EV_SYN, SYN_REPORT, 0));
  EXPECT_EQ(d.frame.slots[0].x, 10);
  // Overrun: the move to 99 is lost with the rest of that frame.
  TouchDecoder_Event(&d, EV_ABS, ABS_MT_POSITION_X, 50);
  TouchDecoder_Event(&d, EV_SYN, SYN_DROPPED, 0);
  TouchDecoder_Event(&d, EV_ABS, ABS_MT_POSITION_X, 99);
  EXPECT_FALSE(TouchDecoder_Event(&d, EV_SYN, SYN_REPORT, 0));
  EXPECT_EQ(d.frame.slots[0].x, 10);
  EXPECT_EQ(d.dropped, 1u);
  TouchDecoder_Event(&d, EV_ABS, ABS_MT_POSITION_X, 70);
  EXPECT_TRUE(TouchDecoder_Event(&d, EV_SYN, SYN_REPORT, 0));
  EXPECT_EQ(d.frame.slots[0].x, 70);
  // A slot beyond what the decoder keeps is ignored, not written out of bounds.
  TouchDecoder_Event(&d, EV_ABS, ABS_MT_SLOT, 1000);
  TouchDecoder_Event(&d, EV_ABS, ABS_MT_TRACKING_ID, 7);
  EXPECT_TRUE(TouchDecoder_Event(&d, EV_SYN, SYN_REPORT, 0));
  EXPECT_EQ(d.frame.active, 1);
  EXPECT_EQ(d.bad_slots, 1u);
}

// ---- Tracker records --------------------------------------------------------------------------

TEST(Tracker, ParsesAWellFormedRecordInInchesAndCentimetres) {
  const char* line = "01   12.34  -5.67  89.01  45.00 -10.50 179.99";
  ASSERT_EQ(strlen(line), 45u);
  TrackerSample s{};
  ASSERT_EQ(Tracker_ParseRecord(line, 45, false, &s), 1);
  EXPECT_EQ(s.station, 1);
  EXPECT_EQ(s.status, ' ');
  EXPECT_NEAR(s.pos_cm[0], 12.34 * 2.54, 1e-9);
  EXPECT_NEAR(s.pos_cm[1], -5.67 * 2.54, 1e-9);
  EXPECT_NEAR(s.pos_cm[2], 89.01 * 2.54, 1e-9);
  EXPECT_DOUBLE_EQ(s.az, 45.0);
  EXPECT_DOUBLE_EQ(s.el, -10.5);
  EXPECT_DOUBLE_EQ(s.roll, 179.99);
  ASSERT_EQ(Tracker_ParseRecord(line, 45, true, &s), 1);
  EXPECT_DOUBLE_EQ(s.pos_cm[0], 12.34);
  // Position only (3 fields).
  ASSERT_EQ(Tracker_ParseRecord("02E   1.00   2.00   3.00", 24, true, &s), 1);
  EXPECT_EQ(s.station, 2);
  EXPECT_EQ(s.status, 'E');
  EXPECT_FALSE(s.has_angles);
}

TEST(Tracker, FieldsThatTouchAreCutByWidth) {
  // "-123.45-100.00" and "13.98-0.9712"-like runs: no space between fields.
  const char* line = "01 -123.45-100.00  13.98-0.9712-179.99+180.00";
  ASSERT_EQ(strlen(line), 45u);
  TrackerSample s{};
  ASSERT_EQ(Tracker_ParseRecord(line, 45, true, &s), 1);
  EXPECT_DOUBLE_EQ(s.pos_cm[0], -123.45);
  EXPECT_DOUBLE_EQ(s.pos_cm[1], -100.0);
  EXPECT_DOUBLE_EQ(s.pos_cm[2], 13.98);
  EXPECT_NEAR(s.az, -0.9712, 1e-12);
  EXPECT_DOUBLE_EQ(s.el, -179.99);
  EXPECT_DOUBLE_EQ(s.roll, 180.0);
}

TEST(Tracker, GarbagePartialAndOtherStationsAreCountedNotFatal) {
  TrackerParser p;
  TrackerParser_Init(&p, 1, true);
  std::string in;
  in += "01   12.34  -5.67  89.01  45.00 -10.50 179.99\r\n";  // good
  in += "  89.01  45.00 -10.50 179.99\r\n";                   // tail of a record: partial
  in += "hello, world\r\n";                                   // garbage
  in += "02    1.00   2.00   3.00   4.00   5.00   6.00\r\n";  // another station
  in += "01   1x.34  -5.67  89.01  45.00 -10.50 179.99\r\n";  // bad field: garbage
  in += std::string(300, '7') + "\r\n";                       // far too long: garbage
  in += "\r\n";                                               // empty: nothing
  in += "01    1.00   2.00   3.00   4.00   5.00   6.00\r\n";  // good
  in += "01    9.00   9.";                                    // cut off
  // Every split of the stream gives the same counts.
  for (size_t split : {size_t{1}, size_t{3}, size_t{47}, in.size()}) {
    TrackerParser_Init(&p, 1, true);
    for (size_t i = 0; i < in.size(); i += split) {
      const size_t n = in.size() - i < split ? in.size() - i : split;
      TrackerParser_Feed(&p, reinterpret_cast<const uint8_t*>(in.data() + i), n);
    }
    TrackerParser_Drop(&p);  // the line is lost: the device went away
    EXPECT_EQ(p.records, 2u) << split;
    EXPECT_EQ(p.garbage, 3u) << split;
    EXPECT_EQ(p.partial, 2u) << split;
    EXPECT_EQ(p.other_station, 1u) << split;
    EXPECT_DOUBLE_EQ(p.last.pos_cm[2], 3.0);
    EXPECT_DOUBLE_EQ(p.last.roll, 6.0);
  }
}

TEST(Tracker, CalibrationMapsAxesScaleAndOrigin) {
  TrackerCalibration c;
  int axes[3];
  EXPECT_FALSE(Tracker_ParseAxes("x,x,z", axes));
  EXPECT_FALSE(Tracker_ParseAxes("x,y", axes));
  ASSERT_TRUE(Tracker_ParseAxes("y,-z,-x", c.axes));
  c.scale = 2;
  TrackerSample s{};
  s.pos_cm[0] = 1, s.pos_cm[1] = 2, s.pos_cm[2] = 3;
  s.az = 10, s.el = 20, s.roll = 30;
  double pos[3], ang[3];
  Tracker_ToWorld(c, s, pos, ang);
  EXPECT_DOUBLE_EQ(pos[0], 4);
  EXPECT_DOUBLE_EQ(pos[1], -6);
  EXPECT_DOUBLE_EQ(pos[2], -2);
  EXPECT_DOUBLE_EQ(ang[0], 30);  // theta = roll
  EXPECT_DOUBLE_EQ(ang[1], 20);  // phi = elevation
  EXPECT_DOUBLE_EQ(ang[2], 10);  // psi = azimuth
  const double here[3] = {25, 22, 0};
  Tracker_CalibrateOrigin(&c, s, here);
  Tracker_ToWorld(c, s, pos, ang);
  EXPECT_DOUBLE_EQ(pos[0], 25);
  EXPECT_DOUBLE_EQ(pos[1], 22);
  EXPECT_DOUBLE_EQ(pos[2], 0);
}

// ---- Tracker device over a pseudo-terminal -----------------------------------------------------

void MakeRaw(int fd) {
  struct termios t;
  ASSERT_EQ(tcgetattr(fd, &t), 0);
  cfmakeraw(&t);
  ASSERT_EQ(tcsetattr(fd, TCSANOW, &t), 0);
}

// A pseudo-terminal pair in raw mode both ends (a cooked one turns CR into NL, delivers lines
// and echoes): the test holds `device` and plays the tracker on it.
struct Pty {
  int device = -1, line = -1;
  char name[128] = {0};
  bool Open() {
    if (openpty(&device, &line, name, nullptr, nullptr) != 0) return false;
    MakeRaw(device);
    MakeRaw(line);
    return true;
  }
  void Send(const std::string& s) {
    ASSERT_EQ(write(device, s.data(), s.size()), static_cast<ssize_t>(s.size()));
  }
  std::string Receive() {
    std::string got;
    char buf[256];
    for (int tries = 0; tries < 50; ++tries) {
      const int flags = fcntl(device, F_GETFL);
      fcntl(device, F_SETFL, flags | O_NONBLOCK);
      const ssize_t n = read(device, buf, sizeof buf);
      fcntl(device, F_SETFL, flags);
      if (n > 0) {
        got.append(buf, static_cast<size_t>(n));
      } else if (!got.empty()) {
        break;
      } else {
        usleep(2000);
      }
    }
    return got;
  }
  void Close() {
    if (device >= 0) close(device);
    if (line >= 0) close(line);
    device = line = -1;
  }
};

// Polls until `pred` holds or a second has passed.
template <class F>
bool PollUntil(TrackerDevice* t, int64_t* now_ms, F pred) {
  for (int i = 0; i < 200; ++i) {
    TrackerDevice_Poll(t, *now_ms);
    if (pred()) return true;
    usleep(5000);
    *now_ms += 5;
  }
  return false;
}

TEST(TrackerDevice, ReadsRecordsSurvivesGarbageAndReconnectsAfterAnUnplug) {
  Pty pty;
  ASSERT_TRUE(pty.Open());
  // The program opens a stable name, as udev's /dev/serial/by-id links are.
  const std::string link = TempPath("tracker");
  unlink(link.c_str());
  ASSERT_EQ(symlink(pty.name, link.c_str()), 0);
  close(pty.line);  // only the program keeps the line open
  pty.line = -1;

  TrackerConfig cfg;
  cfg.station = 1;
  cfg.baud = 115200;
  cfg.centimetres = true;
  TrackerDevice t;
  char error[256];
  int64_t now = 1000;
  ASSERT_TRUE(TrackerDevice_Open(&t, link.c_str(), cfg, now, error, sizeof error)) << error;
  // The set-up commands: ASCII, output list, centimetres, continuous.
  EXPECT_EQ(pty.Receive(), std::string(Tracker_SetupCommands(true)));
  EXPECT_EQ(std::string(Tracker_SetupCommands(true)), "cFO2,4,1\ruC");

  pty.Send("1.00 -10.50 179.99\r\n");  // the tail of a record sent before we listened
  pty.Send("01    1.00   2.00   3.00  10.00  20.00  30.00\r\n");
  pty.Send("\x01\x02garbage\xff\r\n");
  pty.Send("01    4.00   5.");                     // half a record...
  pty.Send("00   6.00  40.00  50.00  60.00\r\n");  // ...and the rest in another write
  ASSERT_TRUE(PollUntil(&t, &now, [&] { return t.parser.records == 2; }));
  EXPECT_EQ(t.parser.garbage, 1u);
  EXPECT_EQ(t.parser.partial, 1u);
  EXPECT_DOUBLE_EQ(t.parser.last.pos_cm[1], 5.0);
  EXPECT_DOUBLE_EQ(t.parser.last.roll, 60.0);

  // Unplugged in the middle of a record: the line hangs up.
  pty.Send("01    7.00");
  ASSERT_TRUE(PollUntil(&t, &now, [&] { return t.parser.length > 0; }));
  pty.Close();
  ASSERT_TRUE(PollUntil(&t, &now, [&] { return t.fd < 0; }));
  EXPECT_EQ(t.unplugs, 1u);
  EXPECT_EQ(t.parser.partial, 2u);  // the record cut by the unplug
  EXPECT_NE(strstr(t.error, "lost"), nullptr) << t.error;
  // Nothing there: polling keeps trying, without crashing and without spinning on open().
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(TrackerDevice_Poll(&t, now));

  // Plugged back (a new terminal behind the same name).
  Pty again;
  ASSERT_TRUE(again.Open());
  unlink(link.c_str());
  ASSERT_EQ(symlink(again.name, link.c_str()), 0);
  close(again.line);
  again.line = -1;
  now += kTrackerRetryMs;
  ASSERT_TRUE(PollUntil(&t, &now, [&] { return t.fd >= 0; }));
  EXPECT_EQ(t.connects, 2u);
  EXPECT_EQ(again.Receive(), std::string(Tracker_SetupCommands(true)));
  again.Send("01   -1.00  -2.00  -3.00   1.00   2.00   3.00\r\n");
  ASSERT_TRUE(PollUntil(&t, &now, [&] { return t.parser.records == 3; }));
  EXPECT_DOUBLE_EQ(t.parser.last.pos_cm[0], -1.0);
  TrackerDevice_Close(&t);
  again.Close();
  unlink(link.c_str());
}

TEST(TrackerDevice, ClosingTheFarEndGivesEioAndAPlugBackIsCounted) {
  // Here the program holds the master side and the test plays the device on the slave:
  // when the slave closes, reading the master fails with EIO.
  int master = -1, slave = -1;
  char name[128];
  ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
  MakeRaw(master);
  MakeRaw(slave);
  TrackerConfig cfg;
  cfg.centimetres = true;
  TrackerDevice t{};
  TrackerDevice_AttachFd(&t, master, cfg);
  const char rec[] = "01    1.00   2.00   3.00  10.00  20.00  30.00\r\n";
  ASSERT_EQ(write(slave, rec, sizeof rec - 1), static_cast<ssize_t>(sizeof rec - 1));
  int64_t now = 0;
  ASSERT_TRUE(PollUntil(&t, &now, [&] { return t.parser.records == 1; }));
  close(slave);
  ASSERT_TRUE(PollUntil(&t, &now, [&] { return t.fd < 0; }));
  EXPECT_EQ(t.unplugs, 1u);
  EXPECT_NE(strstr(t.error, "Input/output error"), nullptr) << t.error;
  EXPECT_FALSE(TrackerDevice_Poll(&t, now + 10000));  // no path: it stays unplugged

  int master2 = -1, slave2 = -1;
  ASSERT_EQ(openpty(&master2, &slave2, name, nullptr, nullptr), 0);
  MakeRaw(master2);
  MakeRaw(slave2);
  TrackerDevice_AttachFd(&t, master2, cfg);
  EXPECT_EQ(t.connects, 2u);
  ASSERT_EQ(write(slave2, rec, sizeof rec - 1), static_cast<ssize_t>(sizeof rec - 1));
  ASSERT_TRUE(PollUntil(&t, &now, [&] { return t.parser.records == 2; }));
  EXPECT_EQ(t.unplugs, 1u);
  TrackerDevice_Close(&t);
  close(slave2);
}

TEST(TrackerDevice, RejectsABadBaudAndAMissingDeviceClearly) {
  TrackerConfig cfg;
  cfg.baud = 1234;
  TrackerDevice t;
  char error[256];
  EXPECT_FALSE(TrackerDevice_Open(&t, "/dev/null", cfg, 0, error, sizeof error));
  EXPECT_NE(strstr(error, "baud 1234"), nullptr) << error;
  cfg.baud = 9600;
  EXPECT_FALSE(TrackerDevice_Open(&t, "/nonexistent/ttyUSB9", cfg, 0, error, sizeof error));
  EXPECT_NE(strstr(error, "cannot open /nonexistent/ttyUSB9"), nullptr) << error;
  EXPECT_EQ(strchr(error, '\n'), nullptr);
  EXPECT_FALSE(TrackerDevice_Poll(&t, 0));  // before the retry time: nothing, no crash
  EXPECT_FALSE(TrackerDevice_Poll(&t, kTrackerRetryMs * 2));
  EXPECT_FALSE(t.not_a_line);  // a missing device may yet be plugged in: retried
  TrackerDevice_Close(&t);
}

TEST(TrackerDevice, ADirectoryIsRefusedNotRetried) {
  // A directory (or a path through a file) never becomes a serial line: hopeless, as a file
  // is, so that the demo refuses it in one line (exit 2) instead of retrying for ever.
  TrackerConfig cfg;
  char error[256];
  for (const char* path : {"/tmp", "/tmp/", "/dev/null/ttyUSB0"}) {
    TrackerDevice t;
    EXPECT_FALSE(TrackerDevice_Open(&t, path, cfg, 0, error, sizeof error)) << path;
    EXPECT_TRUE(t.not_a_line) << path << ": " << error;
    EXPECT_NE(strstr(error, "not a serial line"), nullptr) << error;
    EXPECT_EQ(strchr(error, '\n'), nullptr);
    TrackerDevice_Close(&t);
  }
}

// ---- Input logs
// ----------------------------------------------------------------------------------

TEST(InputLog, LinesRoundTripWithExactNumbers) {
  InputRecord r{};
  r.step = 120;
  r.kind = InputKind::kPose;
  r.index = 2;
  r.pos_e6[0] = 10500000, r.pos_e6[1] = -500000, r.pos_e6[2] = 1;
  r.deg_e6[0] = 110000000, r.deg_e6[1] = -1, r.deg_e6[2] = 0;
  char line[256], error[128];
  ASSERT_TRUE(InputLog_Format(r, line, sizeof line));
  EXPECT_STREQ(line, "120 pose 2 10.500000 -0.500000 0.000001 110.000000 -0.000001 0.000000");
  InputRecord back{};
  ASSERT_EQ(InputLog_Parse(line, &back, error, sizeof error), 1) << error;
  EXPECT_EQ(back.step, 120);
  EXPECT_EQ(back.index, 2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back.pos_e6[k], r.pos_e6[k]);
    EXPECT_EQ(back.deg_e6[k], r.deg_e6[k]);
  }
  EXPECT_EQ(InputLog_Parse("# a comment", &back, error, sizeof error), 0);
  EXPECT_EQ(InputLog_Parse("   ", &back, error, sizeof error), 0);
  ASSERT_EQ(InputLog_Parse("7 tap 0 open", &back, error, sizeof error), 1);
  EXPECT_EQ(back.kind, InputKind::kTap);
  EXPECT_TRUE(back.on);
  ASSERT_EQ(InputLog_Parse("9 splash off", &back, error, sizeof error), 1);
  EXPECT_FALSE(back.on);
  EXPECT_EQ(InputLog_Parse("8 pose 0 1 2 3 4 5", &back, error, sizeof error), -1);
  // A seventh fraction digit is rounded, as a scene's numbers are (Decimal_Parse).
  ASSERT_EQ(InputLog_Parse("8 pose 0 1 2 3 4 5 6.1234567", &back, error, sizeof error), 1);
  EXPECT_EQ(back.deg_e6[2], 6123457);
  // A word too long to hold is refused, not read cut (here its exponent would be lost).
  EXPECT_EQ(
      InputLog_Parse("8 pose 0 0.0000000000000000000000000000000000000000000000000000000000001e64 "
                     "0 0 0 0 0",
                     &back, error, sizeof error),
      -1);
  EXPECT_NE(strstr(error, "...' is not a number"), nullptr) << error;
  // 63 characters fit the reader's word and are read whole; one more is refused, whatever
  // the word is (a step, a command, an index, a number, a keyword).
  const std::string zeros63 = "0." + std::string(60, '0') + "1";  // 63 characters
  ASSERT_EQ(zeros63.size(), 63u);
  ASSERT_EQ(
      InputLog_Parse(("8 pose 0 " + zeros63 + " 0 0 0 0 0").c_str(), &back, error, sizeof error), 1)
      << error;
  EXPECT_EQ(back.pos_e6[0], 0);
  const std::string long_words[] = {
      std::string(64, '1') + " reset",
      "8 " + std::string(64, 'r'),
      "8 tap " + std::string(64, '0') + " open",
      "8 tap 0 open" + std::string(64, 'x'),
      "8 pose 0 " + zeros63 + "0 0 0 0 0 0",
      "8 model " + std::string(58, ' ') + "conventional" + std::string(52, 'l'),
  };
  for (const std::string& text : long_words) {
    EXPECT_EQ(InputLog_Parse(text.c_str(), &back, error, sizeof error), -1) << text;
  }
  EXPECT_EQ(InputLog_Parse("8 pose 0 99999999999 0 0 0 0 0", &back, error, sizeof error), -1);
  EXPECT_NE(strstr(error, "out of range"), nullptr) << error;
  EXPECT_EQ(InputLog_Parse("8 pose 0 10000 -10000 0 3600 -3600 0", &back, error, sizeof error), 1);
  EXPECT_EQ(InputLog_Parse("8 pose 0 0 0 0 0 3600.000001 0", &back, error, sizeof error), -1);
  EXPECT_EQ(InputLog_Parse("x reset", &back, error, sizeof error), -1);
  EXPECT_EQ(InputLog_Parse("3 jump", &back, error, sizeof error), -1);
  EXPECT_NE(strstr(error, "jump"), nullptr);
  int64_t v = 0;
  EXPECT_TRUE(InputLog_ParseE6("-0.5", &v));
  EXPECT_EQ(v, -500000);
  EXPECT_TRUE(InputLog_ParseE6("12", &v));
  EXPECT_EQ(v, 12000000);
  EXPECT_TRUE(InputLog_ParseE6("1e3", &v));  // the scene reader's numbers, exponents too
  EXPECT_EQ(v, 1000000000);
  EXPECT_TRUE(InputLog_ParseE6("-0.0000005", &v));  // half away from zero
  EXPECT_EQ(v, -1);
  EXPECT_FALSE(InputLog_ParseE6("99999999999999999999", &v));  // beyond int64 x 10^6
  EXPECT_FALSE(InputLog_ParseE6("1.5x", &v));
  EXPECT_FALSE(InputLog_ParseE6("", &v));
  EXPECT_FALSE(InputLog_ParseE6(".", &v));
}

TEST(InputLog, ReaderFindsTheEndAndRefusesStepsOutOfOrder) {
  const std::string path = TempPath("order.log");
  FILE* f = fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  fputs("# shizuku input log 1\n5 tap 0 open\n5 tap 0 closed\n9 reset\n3 tap 0 open\n", f);
  fclose(f);
  InputLogReader r;
  char error[512];
  EXPECT_FALSE(InputLogReader_Open(&r, path.c_str(), error, sizeof error));
  EXPECT_NE(strstr(error, ":5: step 3 comes after step 9"), nullptr) << error;
  f = fopen(path.c_str(), "w");
  fputs(
      "# shizuku input log 1\n# scene lab real fixed step_hz 60\n5 tap 0 open\n"
      "5 tap 0 closed\n9 reset\n12 end\n",
      f);
  fclose(f);
  ASSERT_TRUE(InputLogReader_Open(&r, path.c_str(), error, sizeof error)) << error;
  EXPECT_STREQ(r.info, "scene lab real fixed step_hz 60");
  EXPECT_EQ(r.end_step, 12);
  InputRecord rec;
  EXPECT_FALSE(InputLogReader_Next(&r, 4, &rec));
  ASSERT_TRUE(InputLogReader_Next(&r, 5, &rec));
  EXPECT_TRUE(rec.on);
  ASSERT_TRUE(InputLogReader_Next(&r, 5, &rec));
  EXPECT_FALSE(rec.on);
  EXPECT_FALSE(InputLogReader_Next(&r, 5, &rec));
  EXPECT_FALSE(InputLogReader_Next(&r, 8, &rec));
  ASSERT_TRUE(InputLogReader_Next(&r, 9, &rec));
  EXPECT_EQ(rec.kind, InputKind::kReset);
  InputLogReader_Close(&r);
  unlink(path.c_str());
}

TEST(InputLog, ReaderRefusesWhatIsNotALogWithOneLine) {
  const std::string path = TempPath("bad.log");
  InputRecord rec;
  InputLogReader r;
  char error[512];
  struct Case {
    std::string bytes;
    const char* says;
  };
  const Case cases[] = {
      {"", "not a shizuku input log"},                             // empty (/dev/null)
      {"# just a comment\n5 reset\n", "not a shizuku input log"},  // no header
      {"5 reset\n", "not a shizuku input log"},
      {std::string("# shizuku input log 1\n5 re\0set\n", 31), ":2: a NUL byte in the line"},
      {"# shizuku input log 1\n99999999999 end\n", ":2: '99999999999' is not a step number"},
      {"# shizuku input log 1\n" + std::string(600, '7') + "\n", ":2: line too long"},
      {"# shizuku input log 12\n5 reset\n", "not a shizuku input log"},  // another version
      {std::string("# shizuku input log 1\n20 end\0junk", 33), ":2: a NUL byte in the line"},
      // A replay stops at `end`: a record after it would never be applied.
      {"# shizuku input log 1\n5 reset\n9 end\n12 tap 0 open\n",
       ":4: a record after the log's end (line 3)"},
      {"# shizuku input log 1\n9 end\n# a comment\n9 reset\n",
       ":4: a record after the log's end (line 2)"},
      {"# shizuku input log 1\n9 end\n9 end\n", ":3: a record after the log's end (line 2)"},
  };
  for (const Case& c : cases) {
    FILE* f = fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    fwrite(c.bytes.data(), 1, c.bytes.size(), f);
    fclose(f);
    error[0] = 0;
    EXPECT_FALSE(InputLogReader_Open(&r, path.c_str(), error, sizeof error)) << c.says;
    EXPECT_NE(strstr(error, c.says), nullptr) << error;
    EXPECT_EQ(strchr(error, '\n'), nullptr);
  }
  // A directory is not a log either, nor an endless device (refused from its first bytes).
  EXPECT_FALSE(InputLogReader_Open(&r, "/tmp", error, sizeof error));
  EXPECT_NE(strstr(error, "not a file"), nullptr) << error;
  EXPECT_FALSE(InputLogReader_Open(&r, "/dev/zero", error, sizeof error));
  EXPECT_NE(strstr(error, "not a shizuku input log"), nullptr) << error;
  // CR LF line ends are fine.
  FILE* crlf = fopen(path.c_str(), "wb");
  ASSERT_NE(crlf, nullptr);
  fputs("# shizuku input log 1\r\n# scene lab\r\n4 reset\r\n6 end\r\n", crlf);
  fclose(crlf);
  ASSERT_TRUE(InputLogReader_Open(&r, path.c_str(), error, sizeof error)) << error;
  EXPECT_EQ(r.end_step, 6);
  EXPECT_STREQ(r.info, "scene lab");
  InputLogReader_Close(&r);
  (void)rec;
  unlink(path.c_str());
}

TEST(InputLog, AReplayReadsFromAPipe) {
  // `cat play.log | shizuku-demo --input /dev/stdin`: a pipe cannot be read twice, so the
  // reader spools it; the records still arrive at their steps.
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const char text[] = "# shizuku input log 1\n3 tap 0 open\n7 reset\n9 end\n";
  ASSERT_EQ(write(fds[1], text, sizeof text - 1), static_cast<ssize_t>(sizeof text - 1));
  close(fds[1]);
  char path[64];
  snprintf(path, sizeof path, "/dev/fd/%d", fds[0]);
  InputLogReader r;
  char error[512];
  ASSERT_TRUE(InputLogReader_Open(&r, path, error, sizeof error)) << error;
  close(fds[0]);
  EXPECT_EQ(r.end_step, 9);
  InputRecord rec;
  EXPECT_FALSE(InputLogReader_Next(&r, 2, &rec));
  ASSERT_TRUE(InputLogReader_Next(&r, 3, &rec));
  EXPECT_EQ(rec.kind, InputKind::kTap);
  ASSERT_TRUE(InputLogReader_Next(&r, 7, &rec));
  EXPECT_EQ(rec.kind, InputKind::kReset);
  InputLogReader_Close(&r);
}

// ---- Input -> pose, and replay giving the live run's hash -----------------------------------

ControlRay RayFrom(double ox, double oy, double oz, double tx, double ty, double tz) {
  ControlRay r{};
  const double d[3] = {tx - ox, ty - oy, tz - oz};
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  r.origin[0] = ox, r.origin[1] = oy, r.origin[2] = oz;
  for (int k = 0; k < 3; ++k) r.dir[k] = d[k] / len;
  return r;
}

TEST(Control, DragsInAPlaneFacingTheCameraAndStaysAboveTheTable) {
  static SceneDesc desc;
  ASSERT_TRUE(Scene_LoadBuiltin("lab", &desc, nullptr));
  Control c;
  Control_Init(&c, desc);
  EXPECT_EQ(c.selected, 0);  // the beaker: the only movable container
  Control_CycleSelection(&c);
  EXPECT_EQ(c.selected, 0);
  const double eye[3] = {0, 20, 100};
  // A ray through the beaker's centre picks it; one through the glass does not.
  EXPECT_EQ(Control_Pick(&c, RayFrom(eye[0], eye[1], eye[2], -20, 5.3, 0)), 0);
  EXPECT_EQ(Control_Pick(&c, RayFrom(eye[0], eye[1], eye[2], 0, 6.2, 0)), -1);
  const double view[3] = {0, -0.2, -1};
  ASSERT_TRUE(Control_BeginDrag(&c, RayFrom(eye[0], eye[1], eye[2], -20, 6.3, 0), view));
  InputRecord r;
  // Up by 10 cm and right by 5, in the plane z = 0.
  ASSERT_TRUE(Control_Drag(&c, RayFrom(eye[0], eye[1], eye[2], -15, 16.3, 0), &r));
  EXPECT_EQ(r.kind, InputKind::kPose);
  EXPECT_EQ(r.index, 0);
  EXPECT_EQ(r.pos_e6[0], -15000000);
  EXPECT_EQ(r.pos_e6[1], 15300000);
  EXPECT_EQ(r.pos_e6[2], 0);
  // Down into the table: held with its bottom on it.
  ASSERT_TRUE(Control_Drag(&c, RayFrom(eye[0], eye[1], eye[2], -15, -20, 0), &r));
  EXPECT_NEAR(static_cast<double>(r.pos_e6[1]) / 1e6, 5.3, 1e-5);
  Control_EndDrag(&c);
  // A ray grazing the drag plane (or a large tracker scale) reaches far: what is sent stays
  // inside what a log may hold, so that a recorded run always replays.
  const double far[3] = {12000, 5, -30000}, level[3] = {0, 0, 0};
  ASSERT_TRUE(Control_SetPose(&c, 0, far, level, &r));
  EXPECT_EQ(r.pos_e6[0], 10000000000);
  EXPECT_EQ(r.pos_e6[2], -10000000000);
  char line[256], error[200];
  ASSERT_TRUE(InputLog_Format(r, line, sizeof line));
  InputRecord back;
  EXPECT_EQ(InputLog_Parse(line, &back, error, sizeof error), 1) << line << ": " << error;
  EXPECT_FALSE(Control_Drag(&c, RayFrom(eye[0], eye[1], eye[2], 0, 0, 0), &r));
  // Tilted by 90 degrees and pushed down, its side rests on the table: C.y = outer radius.
  ASSERT_TRUE(Control_Tilt(&c, 90, 0, &r));
  EXPECT_EQ(r.deg_e6[0], 90000000);
  EXPECT_NEAR(Control_LowestPoint(&c, 0, c.pos[0], c.ang[0]), 5.3 - 4.3, 1e-9);
  ASSERT_TRUE(Control_BeginDrag(&c, RayFrom(eye[0], eye[1], eye[2], -15, 5.3, 0), view));
  ASSERT_TRUE(Control_Drag(&c, RayFrom(eye[0], eye[1], eye[2], -15, -20, 0), &r));
  EXPECT_NEAR(static_cast<double>(r.pos_e6[1]) / 1e6, 4.3, 1e-5);
  ASSERT_TRUE(Control_Tilt(&c, 100, 0, &r));
  EXPECT_EQ(r.deg_e6[0], -170000000);  // kept within +-180
  const double pos[3] = {1, 2, 3}, ang[3] = {0, 0, 0};
  EXPECT_FALSE(Control_SetPose(&c, 1, pos, ang, &r));  // the glass is not movable
}

// The lowest world y of the outer surface of the world's container 0 as the world holds it
// (its pose and rotation after a step), from the scene's own numbers: a box's corners, or
// the lowest point of each ring of a revolution shape's outer surface (inner radius + wall,
// the outer bottom a wall below the inner one). Between rings the surface is straight, so
// its lowest point is on a ring.
double WorldLowestPoint(const World<double>& w, const ContainerDesc& d) {
  const ContainerState<double>& s = w.container(0);
  const Vec3<double> p = s.pose.position;
  const double wall = static_cast<double>(d.wall.e6) / 1e6;
  auto e6 = [](Dec v) { return static_cast<double>(v.e6) / 1e6; };
  double lowest = 1e300;
  if (d.shape == Shape::kBox) {
    const double h[3] = {e6(d.size.x) / 2, e6(d.size.y) / 2, e6(d.size.z) / 2};
    for (int k = 0; k < 8; ++k) {
      const Vec3<double> v{(k & 1) ? h[0] + wall : -h[0] - wall, (k & 2) ? h[1] : -h[1] - wall,
                           (k & 4) ? h[2] + wall : -h[2] - wall};
      lowest = std::fmin(lowest, p.y + (s.rotation * v).y);
    }
    return lowest;
  }
  std::vector<double> z, r;
  if (d.shape == Shape::kProfile) {
    for (int k = 0; k < d.profile_count; ++k) {
      z.push_back(e6(d.profile_z[k]));
      r.push_back(e6(d.profile_r[k]));
    }
  } else {
    const bool cyl = d.shape == Shape::kCylinder;
    z = {0, e6(d.height)};
    r = {e6(cyl ? d.radius : d.radius_bottom), e6(cyl ? d.radius : d.radius_top)};
  }
  const double half = z.back() / 2;
  z.insert(z.begin(), -wall);
  r.insert(r.begin(), r.front());
  const Vec3<double> axis = s.rotation.c1;  // the container's +y in the world
  const double spread = std::sqrt(std::fmax(0.0, 1 - axis.y * axis.y));
  for (size_t k = 0; k < z.size(); ++k) {
    lowest = std::fmin(lowest, p.y + axis.y * (z[k] - half) - (r[k] + wall) * spread);
  }
  return lowest;
}

TEST(InputControl, NoInputPutsAnyPartOfAContainerUnderTheTable) {
  // Every shape at random tilts and headings, pushed down from far under the table: each
  // comes to rest with its lowest outer point on the table top, as the world then holds it.
  // Among them the vase of the issue (its 6.2 cm bulge, tilted to 90 degrees at y = 1.2,
  // went 5 cm under the table: only the bottom and rim circles were looked at), a
  // wide-bottomed flask and a box on its corner.
  struct Shape_ {
    const char* what;
    const char* container;
  };
  const Shape_ shapes[] = {
      {"vase", "shape = profile\nprofile = 0 1, 5 6, 10 1\nwall = 0.2\n"},
      {"flask", "shape = profile\nprofile = 0 6, 1 6.5, 3 5, 9 1.5, 14 1.5\nwall = 0.3\n"},
      {"bowl", "shape = profile\nprofile = 0 2, 1 5, 2 7, 3 7.5\nwall = 0.5\n"},
      {"box", "shape = box\nsize = 10 6 4\nwall = 0.5\n"},
      {"cylinder", "shape = cylinder\nradius = 4\nheight = 10\nwall = 0.3\n"},
      {"frustum", "shape = frustum\nradius_bottom = 2\nradius_top = 5\nheight = 8\nwall = 0.4\n"},
  };
  static SceneDesc desc;
  static World<double> w;
  static std::vector<unsigned char> buffer;
  uint64_t random = 12345;
  auto uniform = [&random](double lo, double hi) {
    random = random * 6364136223846793005u + 1442695040888963407u;
    return lo + (hi - lo) * static_cast<double>(random >> 11) / 9007199254740992.0;
  };
  for (const Shape_& sh : shapes) {
    for (const char* ground : {"0", "-3.5", "12"}) {
      const std::string text = std::string("[scene]\nname = table\nground_y = ") + ground +
                               "\n[container c]\n" + sh.container +
                               "position = 0 40 0\nmovable = yes\n";
      SceneStatus status;
      ASSERT_TRUE(Scene_Parse(text.data(), text.size(), "table.scene", &desc, &status))
          << status.message;
      buffer.assign(World<double>::BufferBytes(desc), 0);
      ASSERT_EQ(w.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
      Control c;
      Control_Init(&c, desc);
      const double table = static_cast<double>(desc.ground_y.e6) / 1e6;
      for (int k = 0; k < 300; ++k) {
        double pos[3] = {uniform(-20, 20), table - uniform(0, 40), uniform(-20, 20)};
        double ang[3] = {uniform(-180, 180), uniform(-180, 180), uniform(-180, 180)};
        if (k < 6) {  // on its side, on its head, on its corner (box), each way round
          const double fixed[6][3] = {{90, 0, 0},  {-90, 0, 0},     {0, 90, 0},
                                      {180, 0, 0}, {45, 35.264, 0}, {-45, -35.264, 17}};
          for (int j = 0; j < 3; ++j) ang[j] = fixed[k][j];
          pos[1] = table + 1.2;
        }
        InputRecord r;
        ASSERT_TRUE(Control_SetPose(&c, 0, pos, ang, &r));
        ASSERT_TRUE(Input_Apply(&w, r));
        w.Step();
        const double lowest = WorldLowestPoint(w, desc.containers[0]);
        EXPECT_GE(lowest, table - 1e-4)
            << sh.what << " at tilt " << ang[0] << " " << ang[1] << " " << ang[2] << ": "
            << table - lowest << " cm under the table";
        EXPECT_LE(lowest, table + 1e-4) << sh.what << ": lifted off the table";
      }
    }
  }
}

alignas(16) unsigned char g_live[1 << 20];
alignas(16) unsigned char g_replay[1 << 20];

TEST(InputLog, AReplayGivesTheLiveRunsStateHash) {
#if !defined(SHIZUKU_HAVE_SET_POSE)
  GTEST_SKIP() << "the core has no World::SetContainerPose: input cannot move containers";
#else
  static SceneDesc desc;
  ASSERT_TRUE(Scene_LoadBuiltin("tap-cup", &desc, nullptr));
  desc.containers[0].movable = true;  // the cup, moved by "input" below
  const std::string path = TempPath("replay.log");
  static World<Fixed> live, replay, untouched;
  ASSERT_EQ(live.Init(desc, g_live, sizeof g_live), WorldError::kOk);
  Control c;
  Control_Init(&c, desc);
  InputLogWriter w;
  char error[256];
  ASSERT_TRUE(
      InputLogWriter_Open(&w, path.c_str(), "scene tap-cup real fixed", error, sizeof error));
  const double eye[3] = {0, 15, 80}, view[3] = {0, 0, -1};
  // The "person": grabs the cup at step 30, slides it out from under the tap, tips it back
  // under, and at step 200 resets the world; the run ends at step 300.
  int64_t step = 0;
  const int64_t end = 300;
  for (; step < end; ++step) {
    // (A fixed array, not a vector: GCC 12 saw a false -Wfree-nonheap-object in this loop.)
    InputRecord now[4];
    int now_count = 0;
    InputRecord r;
    Control_Sync(&c, live);
    if (step == 30) {
      ASSERT_TRUE(Control_BeginDrag(&c, RayFrom(eye[0], eye[1], eye[2], 0, 4.7, 0), view));
    }
    if (step > 30 && step < 90 &&
        Control_Drag(&c,
                     RayFrom(eye[0], eye[1], eye[2], static_cast<double>(step - 30) * 0.2, 4.7, 0),
                     &r)) {
      now[now_count++] = r;
    }
    if (step >= 100 && step < 130 && Control_Tilt(&c, 1.5, -0.5, &r)) now[now_count++] = r;
    if (step == 200) {
      r = InputRecord{};
      r.kind = InputKind::kReset;
      now[now_count++] = r;
    }
    for (int k = 0; k < now_count; ++k) {
      InputRecord& x = now[k];
      x.step = step;
      InputLogWriter_Write(&w, x);
      if (x.kind == InputKind::kReset) {
        ASSERT_EQ(live.Init(desc, g_live, sizeof g_live), WorldError::kOk);
        Control_Reset(&c);
      } else {
        ASSERT_TRUE(Input_Apply(&live, x));
      }
    }
    if (step == 150) {
      // Mid-run, the input clearly moved the cup.
      ASSERT_TRUE(untouched.Init(desc, g_replay, sizeof g_replay) == WorldError::kOk);
      for (int k = 0; k <= 150; ++k) untouched.Step();
      EXPECT_NE(live.StateHash(), untouched.StateHash());
      EXPECT_NE(ToDouble(live.container(0).pose.position.x), 0.0);
    }
    live.Step();
  }
  InputRecord e{};
  e.kind = InputKind::kEnd;
  e.step = step;
  InputLogWriter_Write(&w, e);
  ASSERT_TRUE(InputLogWriter_Close(&w));
  EXPECT_GT(w.records, 60u);

  InputLogReader rd;
  ASSERT_TRUE(InputLogReader_Open(&rd, path.c_str(), error, sizeof error)) << error;
  ASSERT_EQ(rd.end_step, end);
  ASSERT_EQ(replay.Init(desc, g_replay, sizeof g_replay), WorldError::kOk);
  for (int64_t s = 0; s < rd.end_step; ++s) {
    InputRecord r;
    while (InputLogReader_Next(&rd, s, &r)) {
      if (r.kind == InputKind::kReset) {
        ASSERT_EQ(replay.Init(desc, g_replay, sizeof g_replay), WorldError::kOk);
      } else if (r.kind != InputKind::kEnd) {
        ASSERT_TRUE(Input_Apply(&replay, r));
      }
    }
    ASSERT_FALSE(rd.failed) << rd.error;
    replay.Step();
  }
  InputLogReader_Close(&rd);
  EXPECT_EQ(replay.steps(), live.steps());
  EXPECT_EQ(replay.StateHash(), live.StateHash());
  unlink(path.c_str());
#endif
}

// ---- Rods: selected after the containers, moved like them ------------------------------------

constexpr char kRodScene[] = R"([scene]
name     = rods
features = waves vortex
[container cup]
shape    = cylinder
radius   = 3
height   = 8
wall     = 0.2
position = -15 4.2 0
movable  = yes
[container glass]
shape    = cylinder
radius   = 4
height   = 12
wall     = 0.3
position = 0 6.3 0
volume   = 400
[rod stirrer]
radius   = 0.4
length   = 16
position = 2 8.8 0
movable  = yes
[rod post]
radius   = 0.3
length   = 10
position = 20 5 0
)";

TEST(InputLog, RodLinesRoundTripAndPoseLinesAreAsBefore) {
  InputRecord r{};
  r.step = 40;
  r.kind = InputKind::kRodPose;
  r.index = 1;
  r.pos_e6[0] = 2000000, r.pos_e6[1] = 8800000, r.pos_e6[2] = -1500000;
  r.deg_e6[0] = 15000000, r.deg_e6[1] = 0, r.deg_e6[2] = -90000000;
  char line[256], error[128];
  ASSERT_TRUE(InputLog_Format(r, line, sizeof line));
  EXPECT_STREQ(line, "40 rod 1 2.000000 8.800000 -1.500000 15.000000 0.000000 -90.000000");
  InputRecord back{};
  ASSERT_EQ(InputLog_Parse(line, &back, error, sizeof error), 1) << error;
  EXPECT_EQ(back.kind, InputKind::kRodPose);
  EXPECT_EQ(back.step, 40);
  EXPECT_EQ(back.index, 1);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back.pos_e6[k], r.pos_e6[k]);
    EXPECT_EQ(back.deg_e6[k], r.deg_e6[k]);
  }
  // The container's command is unchanged, word for word.
  r.kind = InputKind::kPose;
  ASSERT_TRUE(InputLog_Format(r, line, sizeof line));
  EXPECT_STREQ(line, "40 pose 1 2.000000 8.800000 -1.500000 15.000000 0.000000 -90.000000");
  ASSERT_EQ(InputLog_Parse(line, &back, error, sizeof error), 1) << error;
  EXPECT_EQ(back.kind, InputKind::kPose);
  // Errors name the command.
  EXPECT_EQ(InputLog_Parse("8 rod x 0 0 0 0 0 0", &back, error, sizeof error), -1);
  EXPECT_STREQ(error, "rod: 'x' is not a rod index");
  EXPECT_EQ(InputLog_Parse("8 pose x 0 0 0 0 0 0", &back, error, sizeof error), -1);
  EXPECT_STREQ(error, "pose: 'x' is not a container index");
  EXPECT_EQ(InputLog_Parse("8 rod 0 0 0 0 0 0", &back, error, sizeof error), -1);
  EXPECT_STREQ(error, "rod: '' is not a number");
  EXPECT_EQ(InputLog_Parse("8 rod 0 0 20000 0 0 0 0", &back, error, sizeof error), -1);
  EXPECT_STREQ(error, "rod: 20000 is out of range (-10000..10000 cm)");
  EXPECT_EQ(InputLog_Parse("8 rod 0 0 0 0 0 0 0 extra", &back, error, sizeof error), -1);
}

TEST(Control, RodsAreSelectedAfterTheContainersAndMovedLikeThem) {
  static SceneDesc desc;
  SceneStatus status;
  ASSERT_TRUE(Scene_Parse(kRodScene, sizeof kRodScene - 1, "rods.scene", &desc, &status))
      << status.message;
  Control c;
  Control_Init(&c, desc);
  EXPECT_EQ(c.container_count, 2);
  EXPECT_EQ(c.rod_count, 2);
  EXPECT_EQ(c.object_count, 4);
  EXPECT_FALSE(Control_IsRod(&c, 1));
  EXPECT_TRUE(Control_IsRod(&c, 2));
  // Tab: the cup, the stirrer (object 2), the cup again; the glass and the post do not move.
  EXPECT_EQ(c.selected, 0);
  EXPECT_STREQ(Control_SelectedName(&c, desc), "cup");
  Control_CycleSelection(&c);
  EXPECT_EQ(c.selected, 2);
  EXPECT_STREQ(Control_SelectedName(&c, desc), "stirrer");
  Control_CycleSelection(&c);
  EXPECT_EQ(c.selected, 0);
  // Picking: the stirrer by a ray within 1 cm of its axis, even inside the glass's sphere;
  // not 2 cm from it (through the glass, which does not move); the cup; never the post.
  const double eye[3] = {0, 20, 100};
  EXPECT_EQ(Control_Pick(&c, RayFrom(eye[0], eye[1], eye[2], 2, 10, 0)), 2);
  EXPECT_EQ(Control_Pick(&c, RayFrom(eye[0], eye[1], eye[2], 2.8, 3, 0)), 2);
  EXPECT_EQ(Control_Pick(&c, RayFrom(eye[0], eye[1], eye[2], 0, 6.3, 0)), -1);
  EXPECT_EQ(Control_Pick(&c, RayFrom(eye[0], eye[1], eye[2], 2, 18.5, 0)), -1);  // above its top
  EXPECT_EQ(Control_Pick(&c, RayFrom(eye[0], eye[1], eye[2], -15, 4.2, 0)), 0);
  EXPECT_EQ(Control_Pick(&c, RayFrom(eye[0], eye[1], eye[2], 20, 5, 0)), -1);
  // A drag of the stirrer (as PressAt does: pick, select, begin) gives `rod 0` commands.
  c.selected = Control_Pick(&c, RayFrom(eye[0], eye[1], eye[2], 2, 10, 0));
  const double view[3] = {0, -0.2, -1};
  ASSERT_TRUE(Control_BeginDrag(&c, RayFrom(eye[0], eye[1], eye[2], 2, 10, 0), view));
  InputRecord r;
  ASSERT_TRUE(Control_Drag(&c, RayFrom(eye[0], eye[1], eye[2], 3, 11, 0), &r));
  EXPECT_EQ(r.kind, InputKind::kRodPose);
  EXPECT_EQ(r.index, 0);
  EXPECT_EQ(r.pos_e6[0], 3000000);
  EXPECT_EQ(r.pos_e6[1], 9800000);
  EXPECT_EQ(r.pos_e6[2], 0);
  // Pushed into the table, it stands on it: its foot (8 cm below its centre) at y = 0.
  ASSERT_TRUE(Control_Drag(&c, RayFrom(eye[0], eye[1], eye[2], 3, -30, 0), &r));
  EXPECT_EQ(r.pos_e6[1], 8000000);
  Control_EndDrag(&c);
  // Lying down (tilted 90 degrees) it rests on its side: its centre a radius above the table.
  ASSERT_TRUE(Control_Tilt(&c, 90, 0, &r));
  EXPECT_EQ(r.kind, InputKind::kRodPose);
  EXPECT_EQ(r.deg_e6[0], 90000000);
  const double low[3] = {3, -5, 0}, lying[3] = {90, 0, 0};
  ASSERT_TRUE(Control_SetPose(&c, 2, low, lying, &r));  // the tracker's way
  EXPECT_NEAR(static_cast<double>(r.pos_e6[1]) / 1e6, 0.4, 1e-6);
  EXPECT_FALSE(Control_SetPose(&c, 3, low, lying, &r));  // the post is not movable
  EXPECT_FALSE(Control_SetPose(&c, 4, low, lying, &r));  // no such object

  // The world takes the commands: the stirrer moves, the post and unknown rods refuse.
  static World<Fixed> w;
  static std::vector<unsigned char> buffer;
  buffer.assign(World<Fixed>::BufferBytes(desc), 0);
  ASSERT_EQ(w.Init(desc, buffer.data(), buffer.size()), WorldError::kOk);
  const double upright[3] = {0, 0, 0}, at[3] = {1.5, 9, -0.5};
  ASSERT_TRUE(Control_SetPose(&c, 2, at, upright, &r));
  ASSERT_TRUE(Input_Apply(&w, r));
  w.Step();
  EXPECT_NEAR(ToDouble(w.rod(0).pose.position.x), 1.5, 1e-4);
  EXPECT_NEAR(ToDouble(w.rod(0).pose.position.y), 9.0, 1e-4);
  EXPECT_NEAR(ToDouble(w.rod(0).pose.position.z), -0.5, 1e-4);
  InputRecord other = r;
  other.index = 1;  // the post
  EXPECT_FALSE(Input_Apply(&w, other));
  other.index = 7;
  EXPECT_FALSE(Input_Apply(&w, other));
  other.kind = InputKind::kPose;  // the same numbers as a container's: container 7
  EXPECT_FALSE(Input_Apply(&w, other));
  // Sync leaves the held stirrer alone and copies the rest; a reset lets go of it.
  c.pos[2][0] = 99;
  c.pos[3][0] = 99;
  Control_Sync(&c, w);
  EXPECT_EQ(c.pos[2][0], 99);
  EXPECT_NEAR(c.pos[3][0], 20, 1e-4);
  Control_Reset(&c);
  EXPECT_EQ(c.selected, 2);  // the selection stays
  Control_Sync(&c, w);
  EXPECT_NEAR(c.pos[2][0], 1.5, 1e-4);
}

TEST(InputLog, AReplayOfARodStirredByHandGivesTheLiveRunsStateHash) {
#if !defined(SHIZUKU_HAVE_SET_POSE)
  GTEST_SKIP() << "the core has no input path";
#else
  // stir with the rod moved by hand instead of its track: the tracker's way (Control_SetPose
  // of the selected object) from step 20, a circle of 1.5 cm at one turn a second.
  static SceneDesc desc;
  ASSERT_TRUE(Scene_LoadBuiltin("stir", &desc, nullptr));
  const std::string path = TempPath("rod.log");
  static World<Fixed> live, replay, untouched;
  ASSERT_EQ(live.Init(desc, g_live, sizeof g_live), WorldError::kOk);
  Control c;
  Control_Init(&c, desc);
  ASSERT_EQ(c.selected, 1);  // the glass does not move: the stirrer is selected
  InputLogWriter w;
  char error[256];
  ASSERT_TRUE(InputLogWriter_Open(&w, path.c_str(), "scene stir real fixed", error, sizeof error));
  const int64_t end = 240;
  for (int64_t step = 0; step < end; ++step) {
    Control_Sync(&c, live);
    InputRecord r;
    if (step >= 20) {
      const double a = 2 * 3.14159265358979 * static_cast<double>(step) / 60;
      const double pos[3] = {1.5 * std::cos(a), 8.8, -1.5 * std::sin(a)}, ang[3] = {0, 0, 0};
      ASSERT_TRUE(Control_SetPose(&c, c.selected, pos, ang, &r));
      ASSERT_EQ(r.kind, InputKind::kRodPose);
      r.step = step;
      InputLogWriter_Write(&w, r);
      ASSERT_TRUE(Input_Apply(&live, r));
    }
    live.Step();
  }
  InputRecord e{};
  e.kind = InputKind::kEnd;
  e.step = end;
  InputLogWriter_Write(&w, e);
  ASSERT_TRUE(InputLogWriter_Close(&w));
  EXPECT_EQ(w.records, 221u);

  InputLogReader rd;
  ASSERT_TRUE(InputLogReader_Open(&rd, path.c_str(), error, sizeof error)) << error;
  ASSERT_EQ(rd.end_step, end);
  ASSERT_EQ(replay.Init(desc, g_replay, sizeof g_replay), WorldError::kOk);
  for (int64_t s = 0; s < rd.end_step; ++s) {
    InputRecord r;
    while (InputLogReader_Next(&rd, s, &r)) {
      if (r.kind != InputKind::kEnd) {
        ASSERT_TRUE(Input_Apply(&replay, r));
      }
    }
    ASSERT_FALSE(rd.failed) << rd.error;
    replay.Step();
  }
  InputLogReader_Close(&rd);
  EXPECT_EQ(replay.StateHash(), live.StateHash());
  EXPECT_EQ(ToDouble(replay.rod(0).pose.position.x), ToDouble(live.rod(0).pose.position.x));
  // The hand's circle is not the track's: the rod and the liquid went elsewhere.
  ASSERT_EQ(untouched.Init(desc, g_replay, sizeof g_replay), WorldError::kOk);
  for (int64_t s = 0; s < end; ++s) untouched.Step();
  EXPECT_NE(untouched.StateHash(), live.StateHash());
  EXPECT_NEAR(
      std::hypot(ToDouble(live.rod(0).pose.position.x), ToDouble(live.rod(0).pose.position.z)), 1.5,
      1e-3);
  unlink(path.c_str());
#endif
}

}  // namespace
}  // namespace test_input
}  // namespace shizuku
