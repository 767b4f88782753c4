// Writes the fuzz targets' seed corpora: fuzz_seeds OUT_DIR [tests/data/*.scene *.log ...]
// makes OUT_DIR/<target>/ for scene, world, input_log, touch and tracker, from the built-in
// scenes, the given scene files and logs, and a few valid touch and tracker streams.
#include <linux/input.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "platform/input/input_log.h"
#include "shizuku/scene.h"

using namespace shizuku;

namespace {

using Bytes = std::vector<uint8_t>;

std::string out_dir;
int written = 0;

void MakeDir(const std::string& path) {
  const size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) mkdir(path.substr(0, slash).c_str(), 0755);
  if (mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) {
    fprintf(stderr, "fuzz_seeds: cannot make %s: %s\n", path.c_str(), strerror(errno));
    exit(2);
  }
}

void Write(const char* target, const std::string& name, const Bytes& b) {
  const std::string path = out_dir + "/" + target + "/" + name;
  FILE* f = fopen(path.c_str(), "wb");
  if (f == nullptr || fwrite(b.data(), 1, b.size(), f) != b.size() || fclose(f) != 0) {
    fprintf(stderr, "fuzz_seeds: cannot write %s\n", path.c_str());
    exit(2);
  }
  ++written;
}

void Append(Bytes* b, const void* p, size_t n) {
  const uint8_t* u = static_cast<const uint8_t*>(p);
  b->insert(b->end(), u, u + n);
}
void Append(Bytes* b, const std::string& s) {
  Append(b, s.data(), s.size());
}

bool ReadFile(const char* path, std::string* out) {
  FILE* f = fopen(path, "rb");
  if (f == nullptr) return false;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) out->append(buf, n);
  fclose(f);
  return true;
}

std::string Stem(const char* path) {
  std::string s = path;
  const size_t slash = s.rfind('/');
  if (slash != std::string::npos) s = s.substr(slash + 1);
  return s;
}

void Int32(Bytes* b, int32_t v) {
  uint32_t u;
  memcpy(&u, &v, sizeof u);
  for (int k = 0; k < 4; ++k) b->push_back(static_cast<uint8_t>(u >> (8 * k)));
}

// World seeds: type byte, scene, NUL, then commands (fuzz_world.cpp says the format).
void WorldSeeds(const std::string& name, const std::string& text, const SceneDesc& d) {
  // 8 and 10: Fixed and float, run again through the whole corner rule and compared.
  for (int type : {0, 2, 3, 4, 8, 10}) {
    Bytes b{static_cast<uint8_t>(type)};
    Append(&b, text);
    b.push_back(0);
    for (int s = 0; s < d.source_count; ++s) b.insert(b.end(), {2, static_cast<uint8_t>(s), 1});
    b.push_back(4 * 20);  // 21 steps
    for (int i = 0; i < d.container_count; ++i) {
      if (!d.containers[i].movable) continue;
      // Tilt it a degree a step while lifting it a millimetre, then pose it outright.
      for (int k = 0; k < 30; ++k)
        b.insert(b.end(), {3, static_cast<uint8_t>(i), 0, 1, 0, 1, 0, 0});
      b.insert(b.end(), {1, static_cast<uint8_t>(i)});
      for (int32_t v : {0, 2148000, 0, 0, 0, 0}) Int32(&b, v);  // y = 10 cm
    }
    b.push_back(4 * 40);
    for (int s = 0; s < d.source_count; ++s) b.insert(b.end(), {2, static_cast<uint8_t>(s), 0});
    b.push_back(4 * 63);
    const char* kind = type == 0   ? "fixed"
                       : type == 2 ? "float"
                       : type == 3 ? "double"
                       : type == 4 ? "fixed-small-pools"
                       : type == 8 ? "fixed-whole-rule"
                                   : "float-whole-rule";
    Write("world", name + "-" + kind + ".bin", b);
  }
}

void Event(Bytes* b, uint16_t type, uint16_t code, int32_t value) {
  struct input_event e;
  memset(&e, 0, sizeof e);
  e.type = type, e.code = code, e.value = value;
  Append(b, &e, sizeof e);
}

void TouchSeeds() {
  {  // one finger: press, drag, lift
    Bytes b{0};
    Event(&b, EV_ABS, ABS_MT_SLOT, 0);
    Event(&b, EV_ABS, ABS_MT_TRACKING_ID, 7);
    Event(&b, EV_ABS, ABS_MT_POSITION_X, 1000);
    Event(&b, EV_ABS, ABS_MT_POSITION_Y, 2000);
    Event(&b, EV_SYN, SYN_REPORT, 0);
    for (int k = 1; k <= 8; ++k) {
      Event(&b, EV_ABS, ABS_MT_POSITION_X, 1000 + 100 * k);
      Event(&b, EV_SYN, SYN_REPORT, 0);
    }
    Event(&b, EV_ABS, ABS_MT_TRACKING_ID, -1);
    Event(&b, EV_SYN, SYN_REPORT, 0);
    Write("touch", "drag.bin", b);
  }
  {  // two fingers twisting, a drop in the middle, a slot out of range
    Bytes b{0x81};
    Event(&b, EV_ABS, ABS_MT_SLOT, 0);
    Event(&b, EV_ABS, ABS_MT_TRACKING_ID, 1);
    Event(&b, EV_ABS, ABS_MT_POSITION_X, 1000);
    Event(&b, EV_ABS, ABS_MT_POSITION_Y, 1000);
    Event(&b, EV_ABS, ABS_MT_SLOT, 1);
    Event(&b, EV_ABS, ABS_MT_TRACKING_ID, 2);
    Event(&b, EV_ABS, ABS_MT_POSITION_X, 3000);
    Event(&b, EV_ABS, ABS_MT_POSITION_Y, 1000);
    Event(&b, EV_SYN, SYN_REPORT, 0);
    for (int k = 1; k <= 6; ++k) {
      Event(&b, EV_ABS, ABS_MT_POSITION_Y, 1000 + 150 * k);
      Event(&b, EV_SYN, SYN_REPORT, 0);
      if (k == 3) Event(&b, EV_SYN, SYN_DROPPED, 0);
    }
    Event(&b, EV_ABS, ABS_MT_SLOT, 12);
    Event(&b, EV_ABS, ABS_MT_TRACKING_ID, 3);
    Event(&b, EV_ABS, ABS_MT_SLOT, 0);
    Event(&b, EV_ABS, ABS_MT_TRACKING_ID, -1);
    Event(&b, EV_ABS, ABS_MT_SLOT, 1);
    Event(&b, EV_ABS, ABS_MT_TRACKING_ID, -1);
    Event(&b, EV_SYN, SYN_REPORT, 0);
    Write("touch", "twist-drop.bin", b);
  }
}

std::string Record(int station, char status, const double* v, int fields) {
  char line[128];
  int n = snprintf(line, sizeof line, "0%d%c", station, status);
  for (int k = 0; k < fields; ++k) n += snprintf(line + n, sizeof line - n, "%7.2f", v[k]);
  return std::string(line, n) + "\r\n";
}

void TrackerSeeds() {
  const double a[6] = {13.98, -0.97, 120.5, 45.0, -12.25, 179.99};
  const double p[3] = {-1.5, 2.25, -33.0};
  std::string s = "12.5 -3.0\r\n";  // the end of a record cut at connecting
  for (int k = 0; k < 4; ++k) {
    double v[6];
    for (int j = 0; j < 6; ++j) v[j] = a[j] + k;
    s += Record(1, ' ', v, 6);
  }
  s += Record(2, ' ', a, 6);
  s += Record(1, 'E', p, 3);
  s += "garbage line\r\n";
  s += std::string(150, '1') + "\r\n";
  s += Record(1, ' ', a, 6).substr(0, 20);  // unplugged part way
  for (int mode : {0, 4, 0x85}) {
    Bytes b{static_cast<uint8_t>(mode)};
    Append(&b, s);
    Write("tracker", "stream-" + std::to_string(mode) + ".bin", b);
  }
  Bytes one{0};
  Append(&one, Record(1, ' ', a, 6).substr(0, 45));
  Write("tracker", "one-record.bin", one);
  Bytes axes{0};
  Append(&axes, "y,-z,-x");
  Write("tracker", "axes.bin", axes);
}

void LogSeed() {
  std::string s = "# shizuku input log 1\n# scene lab real fixed step_hz 60\n";
  InputRecord r{};
  char line[256];
  r.step = 5, r.kind = InputKind::kPose, r.index = 1;
  r.pos_e6[0] = -12500000, r.pos_e6[1] = 22000000, r.deg_e6[0] = 15000000, r.deg_e6[2] = -90000000;
  InputLog_Format(r, line, sizeof line);
  s += std::string(line) + "\n";
  r = InputRecord{};
  r.step = 6, r.kind = InputKind::kTap, r.index = 0, r.on = true;
  InputLog_Format(r, line, sizeof line);
  s += std::string(line) + "\r\n";
  s += "7 reset\n8 splash on\n9 model conventional   # a comment\n\n10 model key\n20 end\n";
  Bytes b;
  Append(&b, s);
  Write("input_log", "every-command.log", b);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: fuzz_seeds OUT_DIR [FILE.scene|FILE.log ...]\n");
    return 2;
  }
  out_dir = argv[1];
  MakeDir(out_dir);
  for (const char* t : {"scene", "world", "input_log", "touch", "tracker"})
    MakeDir(out_dir + "/" + t);
  static SceneDesc desc;
  for (int i = 0; i < Scene_BuiltinCount(); ++i) {
    const std::string text = Scene_BuiltinText(i);
    const std::string name = std::string("builtin-") + Scene_BuiltinName(i);
    Bytes b;
    Append(&b, text);
    Write("scene", name + ".scene", b);
    if (Scene_Parse(text.data(), text.size(), "builtin", &desc, nullptr))
      WorldSeeds(name, text, desc);
    // The same scene in the conventional model (no built-in scene uses it).
    const size_t at = text.find("[scene]\n");
    if (at != std::string::npos) {
      std::string conv = text;
      conv.insert(at + 8, "model = conventional\nparticles_per_ml = 5\n");
      if (Scene_Parse(conv.data(), conv.size(), "builtin", &desc, nullptr)) {
        WorldSeeds(name + "-conventional", conv, desc);
      }
    }
  }
  for (int i = 2; i < argc; ++i) {
    std::string text;
    if (!ReadFile(argv[i], &text)) {
      fprintf(stderr, "fuzz_seeds: cannot read %s\n", argv[i]);
      return 2;
    }
    const std::string name = Stem(argv[i]);
    Bytes b;
    Append(&b, text);
    const bool is_log = name.size() > 4 && name.compare(name.size() - 4, 4, ".log") == 0;
    Write(is_log ? "input_log" : "scene", name, b);
    if (!is_log && Scene_Parse(text.data(), text.size(), "file", &desc, nullptr)) {
      WorldSeeds(name, text, desc);
    }
  }
  LogSeed();
  TouchSeeds();
  TrackerSeeds();
  printf("fuzz_seeds: %d seed files in %s\n", written, out_dir.c_str());
  return 0;
}
