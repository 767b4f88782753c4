// Touch recordings in evemu 1.3 format (platform/input/input_evemu.h) played through the
// evdev decoder and the gestures, as --touch-replay does: tests/data/touch/ holds recordings
// of a phone's and a laptop's panel (made by make_recordings.py there, with what real panels
// send besides the multitouch slots: BTN_TOUCH, ABS_X/Y, pressure, MSC_TIMESTAMP).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "platform/input/input_evemu.h"

namespace shizuku {
namespace test_evemu {
namespace {

std::string DataPath(const char* name) {
  return std::string(SHIZUKU_SOURCE_DIR) + "/tests/data/touch/" + name;
}

struct Played {
  std::vector<TouchAction> actions;
  int presses = 0, moves = 0, releases = 0, twists = 0;
  double twist_deg = 0;
  double first_x = -1, last_x = -1, first_y = -1, last_y = -1;
};

void OnFrame(void* user, const TouchFrame& f);

struct Player {
  TouchReplay replay;
  Played played;
};

void OnFrame(void* user, const TouchFrame& f) {
  Player* p = static_cast<Player*>(user);
  TouchAction out[4];
  const int n = TouchGesture_Update(&p->replay.gesture, f, out);
  for (int i = 0; i < n; ++i) {
    Played& s = p->played;
    s.actions.push_back(out[i]);
    switch (out[i].type) {
      case TouchActionType::kPress:
        ++s.presses;
        s.first_x = s.last_x = out[i].x;
        s.first_y = s.last_y = out[i].y;
        break;
      case TouchActionType::kMove:
        ++s.moves;
        s.last_x = out[i].x;
        s.last_y = out[i].y;
        break;
      case TouchActionType::kRelease:
        ++s.releases;
        break;
      case TouchActionType::kTwist:
        ++s.twists;
        s.twist_deg += out[i].twist_deg;
        break;
    }
  }
}

Played Play(const char* name, TouchRecording* rec) {
  char error[512];
  EXPECT_TRUE(Evemu_Load(DataPath(name).c_str(), rec, error, sizeof error)) << error;
  Player p;
  TouchReplay_Begin(&p.replay, rec);
  // At the demo's timing: a step's worth (1/60 s) at a time.
  for (int64_t t = 0; TouchReplay_Until(&p.replay, t, OnFrame, &p); t += 16667) {
  }
  return p.played;
}

TEST(Evemu, AOneFingerDragMovesAlongTheDrag) {
  TouchRecording rec;
  const Played p = Play("phone-one-finger-drag.events", &rec);
  EXPECT_STREQ(rec.name, "Goodix Capacitive TouchScreen");
  EXPECT_EQ(rec.slots, 10);
  EXPECT_EQ(rec.axes.x_max, 1079);
  EXPECT_EQ(rec.skipped_lines, 0u);
  EXPECT_EQ(p.presses, 1);
  EXPECT_EQ(p.releases, 1);
  EXPECT_EQ(p.twists, 0);
  EXPECT_GT(p.moves, 50);
  // 250 -> 850 of 1080 across, 1400 -> 1300 of 2340 down.
  EXPECT_NEAR(p.first_x, 250.0 / 1079, 0.01);
  EXPECT_NEAR(p.last_x, 850.0 / 1079, 0.01);
  EXPECT_NEAR(p.last_y - p.first_y, -100.0 / 2339, 0.01);
}

TEST(Evemu, ATwoFingerTwistTiltsByItsTurn) {
  TouchRecording rec;
  const Played p = Play("laptop-two-finger-twist.events", &rec);
  EXPECT_EQ(rec.slots, 5);
  EXPECT_EQ(p.moves, 0);
  EXPECT_GT(p.twists, 40);
  EXPECT_NEAR(p.twist_deg, 40.0, 1.5);
}

TEST(Evemu, AParallelTwoFingerScrollTiltsOnlyAFewDegrees) {
  TouchRecording rec;
  const Played p = Play("phone-two-finger-scroll.events", &rec);
  double most = 0, sum = 0;
  for (const TouchAction& a : p.actions) {
    if (a.type != TouchActionType::kTwist) continue;
    sum += a.twist_deg;
    most = std::fmax(most, std::fabs(sum));
  }
  EXPECT_LT(most, 3.0) << "the scroll's fingers stay side by side";
  EXPECT_EQ(p.moves, 0) << "the first finger's press is released when the second comes";
}

TEST(Evemu, FourFingersAtOnceDoNothingStrange) {
  TouchRecording rec;
  const Played p = Play("laptop-four-fingers.events", &rec);
  // The first finger down presses; the second ends that drag; the four move together, so
  // the pair's line barely turns; lifting them one by one starts no new drag.
  EXPECT_EQ(p.presses, 1);
  EXPECT_EQ(p.releases, 1);
  EXPECT_LT(std::fabs(p.twist_deg), 3.0);
  for (const TouchAction& a : p.actions) {
    EXPECT_TRUE(std::isfinite(a.twist_deg) && a.x >= 0 && a.x <= 1 && a.y >= 0 && a.y <= 1);
  }
}

TEST(Evemu, BadLinesAreSkippedAndCounted) {
  const char text[] =
      "# EVEMU 1.3\r\n"
      "N: test panel\r\n"
      "A: 35 0 999 0 0 0\r\n"
      "A: 36 100 599 0 0 0\n"
      "E: 0.5 0003 0039 7\n"        // a 1-digit usec is 500000
      "E: x 0003 0035 1\n"          // bad time
      "E: 0.600000 0003 zz 1\n"     // bad code
      "Q: what is this\n"           // unknown line
      "E: 0.400000 0000 0000 0000"  // backwards in time, no newline at the end
      ;
  TouchRecording rec;
  char error[256];
  ASSERT_TRUE(Evemu_Parse(text, sizeof text - 1, &rec, error, sizeof error)) << error;
  EXPECT_STREQ(rec.name, "test panel");
  EXPECT_EQ(rec.axes.y_min, 100);
  EXPECT_EQ(rec.skipped_lines, 3u);
  EXPECT_EQ(rec.first_skipped_line, 6u);
  ASSERT_EQ(rec.events.size(), 2u);
  EXPECT_EQ(rec.events[0].t_us, 0);
  EXPECT_EQ(rec.events[0].value, 7);
  EXPECT_EQ(rec.events[1].t_us, 0) << "an event stamped before the one before it";
  EXPECT_EQ(rec.backwards, 1u);
}

TEST(Evemu, ASingleTouchScreenIsTakenAsOneSlot) {
  // A resistive panel: ABS_X/Y and BTN_TOUCH only. Pressed at 100, dragged to 900, lifted.
  std::string text = "# EVEMU 1.3\nN: resistive\nA: 00 0 1023 0 0 0\nA: 01 0 1023 0 0 0\n";
  text += "E: 0.000000 0001 014a 0001\nE: 0.000000 0003 0000 0100\nE: 0.000000 0003 0001 0500\n";
  text += "E: 0.000000 0000 0000 0000\n";
  for (int k = 1; k <= 8; ++k) {
    text += "E: 0." + std::to_string(100000 + k * 10000) + " 0003 0000 " +
            std::to_string(100 + 100 * k) + "\nE: 0." + std::to_string(100000 + k * 10000) +
            " 0000 0000 0000\n";
  }
  text += "E: 0.300000 0001 014a 0000\nE: 0.300000 0000 0000 0000\n";
  TouchRecording rec;
  char error[256];
  ASSERT_TRUE(Evemu_Parse(text.data(), text.size(), &rec, error, sizeof error)) << error;
  EXPECT_TRUE(rec.single_touch);
  EXPECT_EQ(rec.skipped_lines, 0u);
  Player p;
  TouchReplay_Begin(&p.replay, &rec);
  TouchReplay_Until(&p.replay, INT64_MAX, OnFrame, &p);
  EXPECT_EQ(p.played.presses, 1);
  EXPECT_EQ(p.played.releases, 1);
  EXPECT_EQ(p.played.moves, 8);
  EXPECT_NEAR(p.played.first_x, 100.0 / 1023, 1e-9);
  EXPECT_NEAR(p.played.last_x, 900.0 / 1023, 1e-9);
}

TEST(Evemu, ARecordingWithoutTouchAxesIsRefusedInOneLine) {
  const char text[] = "# EVEMU 1.3\nN: a mouse\nA: 08 0 100 0 0 0\nE: 0.1 0002 0000 5\n";
  TouchRecording rec;
  char error[256];
  EXPECT_FALSE(Evemu_Parse(text, sizeof text - 1, &rec, error, sizeof error));
  EXPECT_NE(strstr(error, "not a touch screen's recording"), nullptr) << error;
  EXPECT_EQ(strchr(error, '\n'), nullptr);
  EXPECT_FALSE(Evemu_Load("/nonexistent/x.events", &rec, error, sizeof error));
  EXPECT_NE(strstr(error, "/nonexistent/x.events"), nullptr) << error;
}

}  // namespace
}  // namespace test_evemu
}  // namespace shizuku
