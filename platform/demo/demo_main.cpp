// shizuku-demo: runs a scene in a window (X11, or DRM/KMS on a board), or headless writing
// PNG frames and a contact sheet. Links the core, render_gles and the platform backends.
//
// The simulation runs at the scene's fixed step rate; a window frame of any length is
// covered by whole steps (at most kMaxStepsPerFrame; the remainder is carried to the next
// frame). Headless, the scene's duration is simulated and N frames are drawn spread evenly
// over it (the first shows the start, the last the end).
#include <GLES2/gl2.h>
#include <signal.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "platform/common/png_write.h"
#include "platform/common/scene_load.h"
#include "platform/display/display.h"
#include "platform/input/input_control.h"
#include "platform/input/input_log.h"
#include "platform/input/input_touch.h"
#include "platform/input/input_tracker.h"
#include "render_gles/render_font.h"
#include "render_gles/render_frame.h"
#include "render_gles/renderer.h"
#include "shizuku/envelope.h"
#include "shizuku/step_clock.h"
#include "shizuku/world.h"

namespace shizuku {
namespace {

constexpr const char* kUsage =
    "usage: shizuku-demo [SCENE] [options]        (SCENE: a scene file or a built-in name; "
    "default lab)\n"
    "  --headless            no window: write PNG frames (the default without a display)\n"
    "  --platform P          auto (default) | x11 | drm | headless\n"
    "  --frames N            headless: frames spread over the run (default 60); window: quit "
    "after N\n"
    "  --out DIR             where PNG frames go (headless default: shizuku-frames)\n"
    "  --size WxH            pixels (default 640x480)\n"
    "  --seconds S           simulated seconds (default: the scene's duration headless, "
    "unlimited in a window)\n"
    "  --model key|conventional   the falling-liquid model (default: the scene's)\n"
    "  --real fixed|float|double  scalar type of the simulation (default fixed)\n"
    "  --record LOG          write every input command with its step number\n"
    "  --input LOG           replay an input log (live input is then ignored)\n"
    "  --loop                replay the scene's script every `duration` seconds\n"
    "  --bench               headless timing run: one frame per step, no PNG files\n"
    "  --compare-models N    timing runs, in turn (5 rounds): key particles without and with\n"
    "                        splashes, the conventional model at N particles per mL; full\n"
    "                        frames and the falling liquid's own cost, and their ratios\n"
    "  --no-hud              no heads-up text\n"
    "  --layers LIST         draw only these (timing a layer's cost): comma-separated from\n"
    "                        table,taps,puddle,falling,glass,liquid,hud, or none (default: all)\n"
    "  --msaa N              multisampling (0 default)\n"
    "  --touch DEV           an evdev touch screen (/dev/input/eventN)\n"
    "  --tracker DEV         a Polhemus tracker on a serial line (/dev/ttyUSB0)\n"
    "  --tracker-baud B      2400..115200 (default 9600, as the device's switches say)\n"
    "  --tracker-units U     in (default) | cm\n"
    "  --tracker-station N   1..4 (default 1)\n"
    "  --tracker-origin X,Y,Z  cm, world position of the tracker's origin\n"
    "  --tracker-scale S     world cm per tracker cm (default 1)\n"
    "  --tracker-axes A      e.g. x,y,z (default) or y,-z,-x\n"
    "  --list                built-in scenes\n"
    "Keys (window): Tab select, o tap, m model, s splashes, h text, r reset, c calibrate the\n"
    "tracker, arrows turn the view, q/Esc quit. Mouse: drag moves, right-drag and the wheel\n"
    "tilt. docs/controls.md has the details.\n";

constexpr int kMaxStepsPerFrame = 8;
constexpr int kContactTiles = 8;
constexpr int kMaxPending = 4096;

struct Options {
  const char* scene = "lab";
  const char* platform = "auto";
  int frames = -1;
  const char* out = nullptr;
  int width = 640, height = 480;
  double seconds = -1;
  const char* model = nullptr;
  const char* real = "fixed";
  const char* record = nullptr;
  const char* input = nullptr;
  bool loop = false;
  bool bench = false;
  int compare_per_ml = 0;  // --compare-models N: key-particle vs conventional at N per mL
  bool hud = true;
  RenderLayers layers;  // --layers
  int msaa = 0;
  const char* touch = nullptr;
  const char* tracker = nullptr;
  TrackerConfig tracker_config;
  TrackerCalibration calibration;
};

[[noreturn]] void Usage(const char* fmt, const char* a) {
  fputs("shizuku-demo: ", stderr);
  fprintf(stderr, fmt, a);
  fputc('\n', stderr);
  exit(2);
}

long ParseLong(const char* flag, const char* s, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = strtol(s, &end, 10);
  if (end == s || *end != 0 || errno != 0 || v < lo || v > hi) {
    fprintf(stderr, "shizuku-demo: %s: '%s' is not a whole number in %ld..%ld\n", flag, s, lo, hi);
    exit(2);
  }
  return v;
}

double ParseDouble(const char* flag, const char* s, double lo, double hi) {
  char* end = nullptr;
  errno = 0;
  const double v = strtod(s, &end);
  if (end == s || *end != 0 || errno != 0 || !(v >= lo && v <= hi)) {
    fprintf(stderr, "shizuku-demo: %s: '%s' is not a number in %g..%g\n", flag, s, lo, hi);
    exit(2);
  }
  return v;
}

Options ParseArgs(int argc, char** argv) {
  Options o;
  bool scene_given = false;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) Usage("%s needs a value", a);
      return argv[++i];
    };
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      fputs(kUsage, stdout);
      exit(0);
    } else if (strcmp(a, "--list") == 0) {
      for (int k = 0; k < Scene_BuiltinCount(); ++k) printf("%s\n", Scene_BuiltinName(k));
      exit(0);
    } else if (strcmp(a, "--headless") == 0) {
      o.platform = "headless";
    } else if (strcmp(a, "--platform") == 0) {
      o.platform = value();
      if (strcmp(o.platform, "auto") != 0 && strcmp(o.platform, "x11") != 0 &&
          strcmp(o.platform, "drm") != 0 && strcmp(o.platform, "headless") != 0) {
        Usage("--platform: '%s' is not auto, x11, drm or headless", o.platform);
      }
    } else if (strcmp(a, "--frames") == 0) {
      o.frames = static_cast<int>(ParseLong(a, value(), 1, 1000000));
    } else if (strcmp(a, "--out") == 0) {
      o.out = value();
    } else if (strcmp(a, "--size") == 0) {
      const char* s = value();
      int w = 0, h = 0;
      char tail = 0;
      if (sscanf(s, "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192) {
        Usage("--size: '%s' is not WxH with 16..8192 pixels each way", s);
      }
      o.width = w, o.height = h;
    } else if (strcmp(a, "--seconds") == 0) {
      o.seconds = ParseDouble(a, value(), 0, 86400);
    } else if (strcmp(a, "--model") == 0) {
      o.model = value();
      if (strcmp(o.model, "key") != 0 && strcmp(o.model, "conventional") != 0) {
        Usage("--model: '%s' is not key or conventional", o.model);
      }
    } else if (strcmp(a, "--real") == 0) {
      o.real = value();
      if (strcmp(o.real, "fixed") != 0 && strcmp(o.real, "float") != 0 &&
          strcmp(o.real, "double") != 0) {
        Usage("--real: '%s' is not fixed, float or double", o.real);
      }
    } else if (strcmp(a, "--record") == 0) {
      o.record = value();
    } else if (strcmp(a, "--input") == 0) {
      o.input = value();
    } else if (strcmp(a, "--loop") == 0) {
      o.loop = true;
    } else if (strcmp(a, "--bench") == 0) {
      o.bench = true;
    } else if (strcmp(a, "--compare-models") == 0) {
      const long n = ParseLong(a, value(), 1, 1000);
      o.compare_per_ml = static_cast<int>(n);
      o.bench = true;
    } else if (strcmp(a, "--no-hud") == 0) {
      o.hud = false;
    } else if (strcmp(a, "--layers") == 0) {
      const char* list = value();
      RenderLayers chosen;
      chosen.table = chosen.taps = chosen.puddle = chosen.envelope = false;
      chosen.glass = chosen.liquid = chosen.hud = false;
      struct Name {
        const char* word;
        bool RenderLayers::*layer;
      };
      static const Name names[] = {
          {"table", &RenderLayers::table},   {"taps", &RenderLayers::taps},
          {"puddle", &RenderLayers::puddle}, {"falling", &RenderLayers::envelope},
          {"glass", &RenderLayers::glass},   {"liquid", &RenderLayers::liquid},
          {"hud", &RenderLayers::hud}};
      // "none", or names separated by commas; an empty name ("", "a,,b", "a,") is an error.
      for (const char* p = list; strcmp(list, "none") != 0;) {
        const size_t len = strcspn(p, ",");
        bool known = false;
        for (const Name& nm : names) {
          if (len == strlen(nm.word) && strncmp(p, nm.word, len) == 0) {
            chosen.*(nm.layer) = true;
            known = true;
          }
        }
        if (!known) Usage("--layers: '%s' is not a comma-separated list of layers (or none)", list);
        if (p[len] == 0) break;
        p += len + 1;
      }
      o.layers = chosen;
    } else if (strcmp(a, "--msaa") == 0) {
      o.msaa = static_cast<int>(ParseLong(a, value(), 0, 16));
    } else if (strcmp(a, "--touch") == 0) {
      o.touch = value();
    } else if (strcmp(a, "--tracker") == 0) {
      o.tracker = value();
    } else if (strcmp(a, "--tracker-baud") == 0) {
      const char* s = value();
      o.tracker_config.baud = static_cast<int>(ParseLong(a, s, 1, 1000000));
      if (Tracker_BaudConstant(o.tracker_config.baud) == 0) {
        Usage("--tracker-baud: '%s' is not 2400, 4800, 9600, 19200, 38400, 57600 or 115200", s);
      }
    } else if (strcmp(a, "--tracker-units") == 0) {
      const char* s = value();
      if (strcmp(s, "in") != 0 && strcmp(s, "cm") != 0)
        Usage("--tracker-units: '%s' is not in or cm", s);
      o.tracker_config.centimetres = strcmp(s, "cm") == 0;
    } else if (strcmp(a, "--tracker-station") == 0) {
      o.tracker_config.station = static_cast<int>(ParseLong(a, value(), 1, 4));
    } else if (strcmp(a, "--tracker-origin") == 0) {
      const char* s = value();
      double* p = o.calibration.origin;
      char tail = 0;
      if (sscanf(s, "%lf,%lf,%lf%c", &p[0], &p[1], &p[2], &tail) != 3 ||
          !(std::fabs(p[0]) <= 10000 && std::fabs(p[1]) <= 10000 && std::fabs(p[2]) <= 10000)) {
        Usage("--tracker-origin: '%s' is not X,Y,Z (cm, each within +-10000)", s);
      }
    } else if (strcmp(a, "--tracker-scale") == 0) {
      o.calibration.scale = ParseDouble(a, value(), -1000, 1000);
    } else if (strcmp(a, "--tracker-axes") == 0) {
      const char* s = value();
      if (!Tracker_ParseAxes(s, o.calibration.axes)) {
        Usage("--tracker-axes: '%s' is not three of x,y,z with signs, e.g. y,-z,-x", s);
      }
    } else if (a[0] == '-' && a[1] != 0) {
      Usage("unknown option '%s' (--help lists them)", a);
    } else if (scene_given) {
      Usage("more than one scene given ('%s')", a);
    } else {
      o.scene = a;
      scene_given = true;
    }
  }
  if (o.record != nullptr && o.input != nullptr) {
    // The same file by any name (./a.log and a.log, a link): recording would truncate the log
    // being replayed.
    struct stat a, b;
    if (strcmp(o.record, o.input) == 0 || (stat(o.record, &a) == 0 && stat(o.input, &b) == 0 &&
                                           a.st_dev == b.st_dev && a.st_ino == b.st_ino)) {
      Usage("--record and --input name the same file ('%s')", o.record);
    }
  }
  if (o.compare_per_ml > 0 && (o.record != nullptr || o.input != nullptr)) {
    Usage("%s runs the scene many times: it takes no --record or --input", "--compare-models");
  }
  return o;
}

int64_t NowNs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

// Quantiles of durations without storing them: 10 µs bins up to 1 s.
class Durations {
 public:
  void Add(int64_t ns) {
    int64_t b = ns / 10000;
    if (b < 0) b = 0;
    if (b >= kBins) b = kBins - 1;
    ++bins_[b];
    ++count_;
    sum_ns_ += ns;
  }
  double QuantileMs(double q) const {
    if (count_ == 0) return 0;
    const int64_t rank = static_cast<int64_t>(q * static_cast<double>(count_ - 1));
    int64_t seen = 0;
    for (int64_t b = 0; b < kBins; ++b) {
      seen += bins_[b];
      if (seen > rank) return (static_cast<double>(b) + 0.5) * 0.01;
    }
    return 0;
  }
  double MeanMs() const {
    return count_ > 0 ? static_cast<double>(sum_ns_) / 1e6 / static_cast<double>(count_) : 0;
  }
  int64_t count() const { return count_; }
  void Clear() {
    for (int64_t b = 0; b < kBins; ++b) bins_[b] = 0;
    count_ = 0;
    sum_ns_ = 0;
  }

 private:
  static constexpr int64_t kBins = 100000;
  uint32_t bins_[kBins] = {};
  int64_t count_ = 0;
  int64_t sum_ns_ = 0;
};

Durations g_frames;  // whole frames
Durations g_work;    // window: a frame's steps + mesh + draw (without waiting in swap)
Durations g_steps;   // one World::Step each

volatile sig_atomic_t g_quit = 0;
void OnSignal(int) {
  g_quit = 1;
}

alignas(16) unsigned char g_world_buffer[8 << 20];  // the conventional model at N = 40 is big
uint8_t* g_rgb = nullptr;                           // one frame, read back

// The contact sheet: kContactTiles frames at half size, tiled 4 x 2: the first frame, the
// last, and between them, from each equal share of the run, its frame with the most liquid
// in the air (the stream, the pour), so that the sheet tells the experiment's story.
struct Contact {
  int tile_w, tile_h;
  int filled;
  bool has[kContactTiles];
  int64_t score[kContactTiles];  // the tile's frame: µL in the air
  uint8_t* pixels;               // (4 tile_w) x (2 tile_h) RGB
};

// Which tile frame k of `frames` competes for (-1: none), and whether it takes the tile.
int ContactTile(int k, int frames) {
  if (frames <= kContactTiles) return k;
  if (k == 0) return 0;
  if (k == frames - 1) return kContactTiles - 1;
  // Tiles 1 .. kContactTiles-2 share the frames 1 .. frames-2 equally.
  const int inner = kContactTiles - 2;
  return 1 + static_cast<int>(static_cast<int64_t>(k - 1) * inner / (frames - 2));
}
Contact g_contact;

bool MakeDirs(const char* path, char* error, size_t n) {
  char buf[1024];
  if (snprintf(buf, sizeof buf, "%s", path) >= static_cast<int>(sizeof buf)) {
    snprintf(error, n, "--out: the path is longer than %zu characters", sizeof buf - 1);
    return false;
  }
  for (char* p = buf + 1;; ++p) {
    const bool end = *p == 0;
    if (*p == '/' || end) {
      *p = 0;
      if (mkdir(buf, 0755) != 0 && errno != EEXIST) {
        snprintf(error, n, "%.300s: cannot create: %s", buf, strerror(errno));
        return false;
      }
      if (end) break;
      *p = '/';
    }
  }
  struct stat st;
  if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
    snprintf(error, n, "%.300s: not a directory", path);
    return false;
  }
  return true;
}

void ContactAdd(int tile, const uint8_t* rgb, int w, int h, double t_s) {
  Contact& c = g_contact;
  if (c.pixels == nullptr || tile < 0 || tile >= kContactTiles) return;
  if (!c.has[tile]) ++c.filled;
  c.has[tile] = true;
  const int tx = (tile % 4) * c.tile_w, ty = (tile / 4) * c.tile_h;
  const int sheet_w = 4 * c.tile_w;
  for (int y = 0; y < c.tile_h; ++y) {
    for (int x = 0; x < c.tile_w; ++x) {
      for (int k = 0; k < 3; ++k) {
        int sum = 0;
        for (int dy = 0; dy < 2; ++dy) {
          for (int dx = 0; dx < 2; ++dx) {
            const int sx = x * 2 + dx < w ? x * 2 + dx : w - 1;
            const int sy = y * 2 + dy < h ? y * 2 + dy : h - 1;
            sum += rgb[(static_cast<size_t>(sy) * w + sx) * 3 + k];
          }
        }
        c.pixels[(static_cast<size_t>(ty + y) * sheet_w + tx + x) * 3 + k] =
            static_cast<uint8_t>(sum / 4);
      }
    }
  }
  // The time, in the tile's lower left corner, with the heads-up font.
  char label[32];
  snprintf(label, sizeof label, "t=%.2fs", t_s);
  for (int i = 0; label[i] != 0; ++i) {
    for (int gy = -1; gy < 8; ++gy) {
      for (int gx = -1; gx < 6; ++gx) {
        const int px = tx + 3 + i * kFontAdvance + gx, py = ty + c.tile_h - 11 + gy;
        if (px < tx || px >= tx + c.tile_w || py < ty || py >= ty + c.tile_h) continue;
        uint8_t* p = c.pixels + (static_cast<size_t>(py) * sheet_w + px) * 3;
        const bool on = Font_Pixel(static_cast<unsigned char>(label[i]), gx, gy);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(on ? 255 : p[k] / 3);
      }
    }
  }
}

// The state of one run that does not depend on the scalar type.
struct Session {
  const Options* o;
  SceneDesc* desc;
  Platform* platform;
  Renderer* renderer;
  bool headless;
  bool replay;
  InputLogWriter log;
  InputLogReader reader;
  Control control;
  TouchDevice touch;
  TouchGesture gesture;
  bool touch_open;
  TrackerDevice tracker;
  TrackerCalibration calibration;
  bool tracker_open;
  uint64_t tracker_seen;
  InputRecord pending[kMaxPending];
  int pending_count;
  uint64_t pending_dropped;
  int64_t run_step;
  bool quit;
  bool hud;
  bool dragging, tilting;
  int last_x, last_y;
  float yaw, pitch, distance;
  V3 target;
  char dir[1024];
  int written;
  int64_t start_ns;
  char hud_text[1024];
  double fps_smooth;
  bool quiet;               // --compare-models: no per-run report
  int64_t falling_ns[3];    // --compare-models: this run's steps, falling geometry, its pass
  int64_t frames_dropping;  // frames whose falling liquid did not all fit the buffer
  uint32_t most_dropped;    // the most segments or particles left out of one frame
  int64_t last_error_ul;    // the last run's volume ledger error
};

void Queue(Session* s, const InputRecord& r) {
  if (s->replay) return;  // a replay takes its commands from the log only
  if (s->pending_count >= kMaxPending) {
    ++s->pending_dropped;
    return;
  }
  s->pending[s->pending_count++] = r;
}

ControlRay RayAt(Session* s, float px, float py) {
  V3 origin, dir;
  Camera_Ray(*Renderer_Camera(s->renderer), px, py, s->platform->width, s->platform->height,
             &origin, &dir);
  ControlRay r{};
  r.origin[0] = origin.x, r.origin[1] = origin.y, r.origin[2] = origin.z;
  r.dir[0] = dir.x, r.dir[1] = dir.y, r.dir[2] = dir.z;
  return r;
}

void ViewDir(Session* s, double out[3]) {
  const Camera& c = *Renderer_Camera(s->renderer);
  const V3 f = V3_Normalize(c.target - c.eye);
  out[0] = f.x, out[1] = f.y, out[2] = f.z;
}

void UpdateCamera(Session* s) {
  Camera* c = Renderer_Camera(s->renderer);
  c->target = s->target;
  c->eye = Camera_OrbitEye(s->target, s->distance, s->yaw, s->pitch);
}

void PressAt(Session* s, float x, float y) {
  const ControlRay ray = RayAt(s, x, y);
  const int hit = Control_Pick(&s->control, ray);
  if (hit >= 0) s->control.selected = hit;
  double view[3];
  ViewDir(s, view);
  Control_BeginDrag(&s->control, ray, view);
}

void DragTo(Session* s, float x, float y) {
  InputRecord r;
  if (Control_Drag(&s->control, RayAt(s, x, y), &r)) Queue(s, r);
}

void Tilt(Session* s, double dtheta, double dphi) {
  InputRecord r;
  if (Control_Tilt(&s->control, dtheta, dphi, &r)) Queue(s, r);
}

// What a toggle stands at once the commands already queued for the next step are applied:
// pressing a key twice before a step must toggle back.
bool Pending(const Session* s, InputKind kind, int index, bool now) {
  for (int i = s->pending_count - 1; i >= 0; --i) {
    const InputRecord& r = s->pending[i];
    if (r.kind == kind && (kind != InputKind::kTap || r.index == index)) return r.on;
    if (r.kind == InputKind::kReset && kind == InputKind::kTap) return false;  // reset: closed
  }
  return now;
}

template <class R>
void HandleKey(Session* s, World<R>* w, int key) {
  InputRecord r{};
  if (s->replay && (key == 'o' || key == 'm' || key == 's' || key == 'r')) {
    static bool told = false;
    if (!told) printf("shizuku-demo: replaying %s: live commands are ignored\n", s->o->input);
    told = true;
    return;
  }
  switch (key) {
    case 'q':
    case kKeyEscape:
      s->quit = true;
      break;
    case kKeyTab:
      Control_CycleSelection(&s->control);
      break;
    case 'o': {
      bool any = false;
      for (int i = 0; i < w->source_count(); ++i) {
        if (w->source(i).has_open) continue;  // scheduled by the scene
        r.kind = InputKind::kTap;
        r.index = i;
        r.on = !Pending(s, InputKind::kTap, i, w->source(i).input_open);
        Queue(s, r);
        any = true;
      }
      if (!any) printf("shizuku-demo: o: every tap of this scene follows its `open` schedule\n");
      break;
    }
    case 'm':
      // The model is chosen when the world is built: switching restarts the scene.
      r.kind = InputKind::kModel;
      r.on = !Pending(s, InputKind::kModel, 0, w->model() == ModelKind::kConventional);
      Queue(s, r);
      printf("shizuku-demo: m: %s model (the scene restarts)\n",
             r.on ? "conventional" : "key-particle");
      break;
    case 's':
      r.kind = InputKind::kSplash;
      r.on = !Pending(s, InputKind::kSplash, 0, (s->desc->features & kFeatureSplash) != 0);
      Queue(s, r);
      printf("shizuku-demo: s: splashes %s from the next reset (r)\n", r.on ? "on" : "off");
      break;
    case 'h':
      s->hud = !s->hud;
      break;
    case 'r':
      r.kind = InputKind::kReset;
      Queue(s, r);
      break;
    case 'c':
      if (s->tracker_open && s->tracker.parser.records > 0 && s->control.selected >= 0) {
        Tracker_CalibrateOrigin(&s->calibration, s->tracker.parser.last,
                                s->control.pos[s->control.selected]);
        printf("shizuku-demo: c: tracker origin set to %.2f %.2f %.2f cm\n",
               s->calibration.origin[0], s->calibration.origin[1], s->calibration.origin[2]);
      }
      break;
    case kKeyLeft:
    case kKeyRight:
      s->yaw += key == kKeyLeft ? -0.08f : 0.08f;
      UpdateCamera(s);
      break;
    case kKeyUp:
    case kKeyDown:
      s->pitch += key == kKeyUp ? 0.05f : -0.05f;
      if (s->pitch > 1.45f) s->pitch = 1.45f;
      if (s->pitch < -0.2f) s->pitch = -0.2f;
      UpdateCamera(s);
      break;
    default:
      break;
  }
}

template <class R>
bool InitWorld(Session* s, World<R>* w) {
  const WorldError e = w->Init(*s->desc, g_world_buffer, sizeof g_world_buffer);
  if (e != WorldError::kOk) {
    fprintf(stderr, "shizuku-demo: %s: %s\n", s->o->scene, WorldError_Text(e));
    return false;
  }
  if (s->o->loop && s->desc->duration.e6 > 0) w->SetLoop(s->desc->duration.e6);
  return true;
}

// Applies one command before the step `run_step`, and logs it with that step number.
template <class R>
void ApplyRecord(Session* s, World<R>* w, InputRecord r, PuddleState* puddle) {
  r.step = s->run_step;
  if (s->log.file != nullptr && r.kind != InputKind::kEnd) InputLogWriter_Write(&s->log, r);
  switch (r.kind) {
    case InputKind::kPose:
    case InputKind::kTap:
      if (!Input_Apply(w, r) && r.kind == InputKind::kPose) {
        static bool told = false;
        if (!told) {
          fprintf(stderr,
                  "shizuku-demo: container %d cannot be moved by input (not movable, or "
                  "the core has no World::SetContainerPose)\n",
                  r.index);
          told = true;
        }
      }
      break;
    case InputKind::kReset:
      if (!InitWorld(s, w)) exit(1);
      Control_Reset(&s->control);
      PuddleState_Init(puddle, *s->desc);
      break;
    case InputKind::kModel:
      s->desc->model = r.on ? ModelKind::kConventional : ModelKind::kKey;
      if (!InitWorld(s, w)) exit(1);
      Control_Reset(&s->control);
      PuddleState_Init(puddle, *s->desc);
      break;
    case InputKind::kSplash:
      if (r.on) {
        s->desc->features |= kFeatureSplash;
      } else {
        s->desc->features &= ~static_cast<uint32_t>(kFeatureSplash);
      }
      break;
    case InputKind::kEnd:
      break;
  }
}

template <class R>
void StepOnce(Session* s, World<R>* w, PuddleState* puddle) {
  if (s->replay) {
    InputRecord r;
    while (InputLogReader_Next(&s->reader, s->run_step, &r)) ApplyRecord(s, w, r, puddle);
    if (s->reader.failed) {
      fprintf(stderr, "shizuku-demo: %s\n", s->reader.error);
      exit(2);
    }
  } else {
    for (int i = 0; i < s->pending_count; ++i) ApplyRecord(s, w, s->pending[i], puddle);
    s->pending_count = 0;
  }
  const int64_t t0 = NowNs();
  w->Step();
  const int64_t dt = NowNs() - t0;
  g_steps.Add(dt);
  s->falling_ns[0] += dt;
  ++s->run_step;
}

template <class R>
const char* BuildHud(Session* s, const World<R>& w) {
  char* t = s->hud_text;
  const size_t cap = sizeof s->hud_text;
  int n = snprintf(t, cap, "%s  t %.2f s  %s  %s\n", s->desc->name,
                   static_cast<double>(w.time_us()) / 1e6, RealName<R>(),
                   w.model() == ModelKind::kConventional ? "conventional" : "key");
  if (s->headless) {
    // Headless frames are seconds of simulation apart: a frame rate would mean nothing, and
    // timings would make two runs' PNG files differ. The step number instead (timings are
    // printed at the end of the run).
    n += snprintf(t + n, cap - static_cast<size_t>(n), "headless  step %lld of %d Hz\n",
                  static_cast<long long>(s->run_step), s->desc->step_hz);
  } else {
    n += snprintf(t + n, cap - static_cast<size_t>(n), "fps %.0f  frame %.1f ms  step %.0f us\n",
                  s->fps_smooth, g_frames.QuantileMs(0.5), g_steps.QuantileMs(0.5) * 1000);
  }
  for (int i = 0; i < w.container_count() && n > 0 && static_cast<size_t>(n) < cap; ++i) {
    const ContainerState<R>& c = w.container(i);
    n += snprintf(t + n, cap - static_cast<size_t>(n), "%-10.10s %7.1f mL%s\n", c.name,
                  static_cast<double>(c.volume_ul) / 1000.0,
                  !s->headless && i == s->control.selected ? "  <" : "");
  }
  const VolumeLedger l = w.Ledger();
  if (n > 0 && static_cast<size_t>(n) < cap) {
    n += snprintf(t + n, cap - static_cast<size_t>(n), "falling %.1f mL  table %.1f mL",
                  static_cast<double>(l.falling_ul) / 1000.0,
                  static_cast<double>(l.ground_ul) / 1000.0);
  }
  if (!s->headless && n > 0 && static_cast<size_t>(n) < cap) {
    snprintf(t + n, cap - static_cast<size_t>(n), "\n%s[Tab] select  drag move  wheel tilt  [q]uit",
             s->replay ? "replay  " : "");
  }
  return t;
}

RenderFrame g_frame;

template <class R>
void Draw(Session* s, World<R>* w, PuddleState* puddle) {
  static MeshBuffer mesh;
  mesh = Renderer_EnvelopeBuffer(s->renderer);
  Control_Sync(&s->control, *w);
  const int64_t t0 = NowNs();
  RenderFrame_FromWorld(*w, &mesh, puddle, &g_frame, Renderer_Camera(s->renderer));
  s->falling_ns[1] += NowNs() - t0;
  g_frame.selected = s->headless ? -1 : s->control.selected;
  g_frame.hud = s->hud ? BuildHud(s, *w) : nullptr;
  Renderer_Draw(s->renderer, g_frame, s->platform->width, s->platform->height);
  const RenderStats stats = Renderer_Stats(s->renderer);
  s->falling_ns[2] += stats.falling_pass_ns;
  if (stats.envelope_segments_dropped > 0) {
    ++s->frames_dropping;
    if (stats.envelope_segments_dropped > s->most_dropped) {
      s->most_dropped = stats.envelope_segments_dropped;
    }
  }
}

size_t g_rgb_bytes = 0;

bool WriteFrame(Session* s, int index, char* error, size_t n) {
  const size_t bytes = static_cast<size_t>(s->platform->width) * s->platform->height * 3;
  if (bytes > g_rgb_bytes) {
    free(g_rgb);
    g_rgb = static_cast<uint8_t*>(malloc(bytes));
    g_rgb_bytes = g_rgb != nullptr ? bytes : 0;
  }
  if (g_rgb == nullptr || !s->platform->read_rgb(s->platform, g_rgb)) {
    snprintf(error, n, "cannot read the frame back");
    return false;
  }
  char path[1100];
  snprintf(path, sizeof path, "%s/frame_%04d.png", s->dir, index);
  if (!Png_WriteRgb(path, g_rgb, s->platform->width, s->platform->height, error, n)) return false;
  ++s->written;
  return true;
}

void OnTouchFrame(void* user, const TouchFrame& f) {
  Session* s = static_cast<Session*>(user);
  TouchAction actions[4];
  const int n = TouchGesture_Update(&s->gesture, f, actions);
  for (int i = 0; i < n; ++i) {
    const TouchAction& a = actions[i];
    const float x = static_cast<float>(a.x * s->platform->width);
    const float y = static_cast<float>(a.y * s->platform->height);
    switch (a.type) {
      case TouchActionType::kPress:
        PressAt(s, x, y);
        break;
      case TouchActionType::kMove:
        DragTo(s, x, y);
        break;
      case TouchActionType::kRelease:
        Control_EndDrag(&s->control);
        break;
      case TouchActionType::kTwist:
        Tilt(s, a.twist_deg, 0);
        break;
    }
  }
}

template <class R>
void PollInput(Session* s, World<R>* w) {
  PlatformEvent e;
  while (s->platform->poll(s->platform, &e)) {
    switch (e.type) {
      case PlatformEventType::kQuit:
        s->quit = true;
        break;
      case PlatformEventType::kKeyDown:
        HandleKey(s, w, e.key);
        break;
      case PlatformEventType::kButtonDown:
        if (e.button == 1) {
          PressAt(s, static_cast<float>(e.x), static_cast<float>(e.y));
          s->dragging = true;
        } else if (e.button == 3) {
          s->tilting = true;
        }
        s->last_x = e.x, s->last_y = e.y;
        break;
      case PlatformEventType::kButtonUp:
        if (e.button == 1) {
          s->dragging = false;
          Control_EndDrag(&s->control);
        } else if (e.button == 3) {
          s->tilting = false;
        }
        break;
      case PlatformEventType::kMotion:
        if (s->dragging) DragTo(s, static_cast<float>(e.x), static_cast<float>(e.y));
        // Right-drag: right tips the top towards +x (theta < 0), down towards the viewer.
        if (s->tilting) Tilt(s, -0.4 * (e.x - s->last_x), 0.4 * (e.y - s->last_y));
        s->last_x = e.x, s->last_y = e.y;
        break;
      case PlatformEventType::kWheel:
        Tilt(s, 5.0 * e.wheel, 0);
        break;
      case PlatformEventType::kResize:
      case PlatformEventType::kNone:
        break;
    }
  }
  if (s->touch_open && !TouchDevice_Poll(&s->touch, OnTouchFrame, s)) {
    fprintf(stderr, "shizuku-demo: touch: %s is gone\n", s->o->touch);
    s->touch_open = false;
  }
  if (s->tracker_open) {
    const bool was = s->tracker.fd >= 0;
    TrackerDevice_Poll(&s->tracker, NowNs() / 1000000);
    const bool is = s->tracker.fd >= 0;
    if (was && !is) fprintf(stderr, "shizuku-demo: %s; retrying\n", s->tracker.error);
    if (!was && is) fprintf(stderr, "shizuku-demo: tracker: %s connected\n", s->tracker.path);
    if (s->tracker.parser.records != s->tracker_seen && s->control.selected >= 0) {
      s->tracker_seen = s->tracker.parser.records;
      double pos[3], ang[3];
      Tracker_ToWorld(s->calibration, s->tracker.parser.last, pos, ang);
      if (!s->tracker.parser.last.has_angles) {
        // A position-only output list moves the container and leaves its tilt alone.
        for (int k = 0; k < 3; ++k) ang[k] = s->control.ang[s->control.selected][k];
      }
      InputRecord r;
      if (Control_SetPose(&s->control, s->control.selected, pos, ang, &r)) Queue(s, r);
    }
  }
}

template <class R>
int Run(Session* s) {
  static World<R> world;
  World<R>* w = &world;
  if (!InitWorld(s, w)) return 1;
  PuddleState puddle;
  PuddleState_Init(&puddle, *s->desc);
  const Options& o = *s->o;
  const int hz = s->desc->step_hz;
  int64_t total = -1;  // steps to run; -1: until quit
  if (o.seconds >= 0) {
    total = static_cast<int64_t>(o.seconds * hz + 0.5);
  } else if (s->replay && s->reader.end_step >= 0) {
    total = s->reader.end_step;
  } else if (s->headless) {
    total = static_cast<int64_t>(static_cast<double>(s->desc->duration.e6) / 1e6 * hz + 0.5);
  }
  char error[512];
  s->start_ns = NowNs();
  if (s->headless) {
    int frames = o.bench ? static_cast<int>(total + 1) : o.frames > 0 ? o.frames : 60;
    if (frames > total + 1) frames = static_cast<int>(total + 1);
    for (int k = 0; k < frames && !g_quit; ++k) {
      const int64_t target = frames == 1 ? total : (k * total + (frames - 1) / 2) / (frames - 1);
      const int64_t t0 = NowNs();
      while (s->run_step < target && !g_quit) StepOnce(s, w, &puddle);
      Draw(s, w, &puddle);
      glFinish();
      const int64_t t1 = NowNs();
      g_frames.Add(t1 - t0);
      if (!o.bench) {
        if (!WriteFrame(s, k, error, sizeof error)) {
          fprintf(stderr, "shizuku-demo: %s\n", error);
          return 1;
        }
        const int tile = ContactTile(k, frames);
        const VolumeLedger l = w->Ledger();
        const int64_t in_air = l.falling_ul + l.droplets_ul;
        if (!g_contact.has[tile] || in_air > g_contact.score[tile]) {
          g_contact.score[tile] = in_air;
          ContactAdd(tile, g_rgb, s->platform->width, s->platform->height,
                     static_cast<double>(w->time_us()) / 1e6);
        }
      }
    }
  } else {
    // Whole steps for each frame's real time, at most kMaxStepsPerFrame, the rest carried.
    StepClock clock(hz, kMaxStepsPerFrame);
    int64_t last = NowNs();
    int frames = 0;
    while (!s->quit && !g_quit) {
      const int64_t frame_start = NowNs();
      PollInput(s, w);
      const int steps = clock.StepsFor((frame_start - last) / 1000);
      last = frame_start;
      for (int i = 0; i < steps && (total < 0 || s->run_step < total); ++i) StepOnce(s, w, &puddle);
      Draw(s, w, &puddle);
      const int64_t work_end = NowNs();
      g_work.Add(work_end - frame_start);
      if (o.out != nullptr && !WriteFrame(s, frames, error, sizeof error)) {
        fprintf(stderr, "shizuku-demo: %s\n", error);
        return 1;
      }
      s->platform->swap(s->platform);
      const int64_t frame_end = NowNs();
      if (frames > 0) g_frames.Add(frame_end - frame_start);  // the first includes start-up
      const double ft = static_cast<double>(frame_end - frame_start) / 1e9;
      if (ft > 0) s->fps_smooth = s->fps_smooth == 0 ? 1 / ft : 0.95 * s->fps_smooth + 0.05 / ft;
      ++frames;
      if (o.frames > 0 && frames >= o.frames) s->quit = true;
      if (total >= 0 && s->run_step >= total) s->quit = true;
    }
    if (clock.dropped_steps() > 0) {
      printf(
          "shizuku-demo: %lld steps of real time were not simulated (frames slower than "
          "%d steps)\n",
          static_cast<long long>(clock.dropped_steps()), kMaxStepsPerFrame);
    }
  }
  // Pending commands were never applied: they did not change the world.
  if (s->log.file != nullptr) {
    InputRecord end{};
    end.kind = InputKind::kEnd;
    end.step = s->run_step;
    InputLogWriter_Write(&s->log, end);
  }
  const double wall = static_cast<double>(NowNs() - s->start_ns) / 1e9;
  const VolumeLedger l = w->Ledger();
  s->last_error_ul = l.error_ul;
  if (s->quiet) return 0;
  printf(
      "shizuku-demo: %s (%s, %s model) on %s %dx%d: %lld steps, %.2f s simulated "
      "in %.2f s\n",
      s->desc->name, RealName<R>(),
      w->model() == ModelKind::kConventional ? "conventional" : "key-particle", s->platform->name,
      s->platform->width, s->platform->height, static_cast<long long>(s->run_step),
      static_cast<double>(s->run_step) / hz, wall);
  const double mean = g_frames.MeanMs();
  printf("frames %lld  frame ms median %.2f p99 %.2f  fps %.1f  (%s)\n",
         static_cast<long long>(g_frames.count()), g_frames.QuantileMs(0.5),
         g_frames.QuantileMs(0.99), mean > 0 ? 1000.0 / mean : 0.0,
         s->headless ? "steps + envelope mesh + draw + glFinish; no readback, no PNG"
                     : "whole frames: input, steps, mesh, draw, swap");
  if (!s->headless) {
    printf("work ms median %.2f p99 %.2f  (steps + mesh + draw, without swap)\n",
           g_work.QuantileMs(0.5), g_work.QuantileMs(0.99));
  }
  printf("step us median %.1f p99 %.1f  (%lld steps)\n", g_steps.QuantileMs(0.5) * 1000,
         g_steps.QuantileMs(0.99) * 1000, static_cast<long long>(g_steps.count()));
  for (int i = 0; i < w->container_count(); ++i) {
    const ContainerState<R>& c = w->container(i);
    printf("container %s: %.1f mL at %.2f %.2f %.2f\n", c.name,
           static_cast<double>(c.volume_ul) / 1000.0, ToDouble(c.pose.position.x),
           ToDouble(c.pose.position.y), ToDouble(c.pose.position.z));
  }
  printf("volume error %lld uL\n", static_cast<long long>(l.error_ul));
  if (s->frames_dropping > 0) {
    printf(
        "falling liquid not all drawn in %lld frames (at most %u parts left out of one: the "
        "renderer's buffer holds %u vertices)\n",
        static_cast<long long>(s->frames_dropping), s->most_dropped,
        Renderer_EnvelopeBuffer(s->renderer).vertex_capacity);
  }
  printf("state_hash %016llx\n", static_cast<unsigned long long>(w->StateHash()));
  if (s->pending_dropped > 0) {
    printf("input: %llu commands dropped (queue full)\n",
           static_cast<unsigned long long>(s->pending_dropped));
  }
  if (s->o->touch != nullptr) {
    const TouchDecoder& d = s->touch.decoder;
    printf(
        "touch: %llu frames, %llu events, %llu drops (%llu read back from the device), %llu "
        "events of slots beyond %d\n",
        static_cast<unsigned long long>(d.frames), static_cast<unsigned long long>(d.events),
        static_cast<unsigned long long>(d.dropped),
        static_cast<unsigned long long>(s->touch.resyncs),
        static_cast<unsigned long long>(d.bad_slots), kTouchSlots);
  }
  if (s->tracker_open) {
    const TrackerParser& p = s->tracker.parser;
    printf("tracker: %llu records, %llu garbage, %llu partial, %llu other station, %llu unplugs\n",
           static_cast<unsigned long long>(p.records), static_cast<unsigned long long>(p.garbage),
           static_cast<unsigned long long>(p.partial),
           static_cast<unsigned long long>(p.other_station),
           static_cast<unsigned long long>(s->tracker.unplugs));
  }
  return 0;
}

// --compare-models N: the thesis's comparison (its table 4.1: the conventional model, key
// particles without splashes, key particles with splashes) in one process, in turn, the
// order rotating by round. Two figures per run:
//  * the full frame (steps + mesh + draw + glFinish, one frame per step), median;
//  * the falling liquid's own cost per frame: the steps, building its geometry (envelope
//    meshes and droplets, or the particle quads) and its pass on the GPU (upload + draw,
//    between two glFinish), summed over the run and divided by the frames. This is what the
//    thesis compared ("the processing speed of the liquid in the falling state"); a separate
//    run, because the two glFinish stall the pipeline and would distort the full frame.
int CompareModels(Session* s, SceneDesc* desc, const Platform& platform) {
  constexpr int kRounds = 5, kVariants = 3;
  const char* const names[kVariants] = {"key, no splashes", "key, splashes", "conventional"};
  const uint32_t features = desc->features;
  const ModelKind model = desc->model;
  const int per_ml = desc->particles_per_ml;
  double frame_median[kVariants][kRounds] = {}, frame_mean[kVariants][kRounds] = {};
  double falling[kVariants][4][kRounds] = {};  // total, steps, geometry, pass
  s->quiet = true;
  for (int r = 0; r < kRounds; ++r) {
    for (int timed = 0; timed < 2; ++timed) {
      Renderer_TimeFallingPass(s->renderer, timed == 1);
      for (int k = 0; k < kVariants; ++k) {
        const int v = (k + r) % kVariants;
        desc->features =
            v == 1 ? features | kFeatureSplash : features & ~static_cast<uint32_t>(kFeatureSplash);
        desc->model = v == 2 ? ModelKind::kConventional : ModelKind::kKey;
        desc->particles_per_ml = s->o->compare_per_ml;
        s->run_step = 0;
        s->falling_ns[0] = s->falling_ns[1] = s->falling_ns[2] = 0;
        s->frames_dropping = 0;
        s->most_dropped = 0;
        g_frames.Clear();
        g_steps.Clear();
        if (Run<Fixed>(s) != 0) return 1;
        if (s->last_error_ul != 0) {
          fprintf(stderr, "shizuku-demo: %s: volume error %lld uL\n", names[v],
                  static_cast<long long>(s->last_error_ul));
          return 1;
        }
        if (s->frames_dropping > 0) {
          fprintf(stderr,
                  "shizuku-demo: %s: falling liquid not all drawn in %lld frames (more than "
                  "%u quads in the air at once): the comparison needs a smaller N\n",
                  names[v], static_cast<long long>(s->frames_dropping),
                  Renderer_EnvelopeBuffer(s->renderer).vertex_capacity / 4);
          return 1;
        }
        const double frames = static_cast<double>(g_frames.count() > 0 ? g_frames.count() : 1);
        if (timed == 1) {
          for (int c = 0; c < 3; ++c)
            falling[v][c + 1][r] = static_cast<double>(s->falling_ns[c]) / 1e3 / frames;
          falling[v][0][r] = falling[v][1][r] + falling[v][2][r] + falling[v][3][r];
        } else {
          frame_median[v][r] = g_frames.QuantileMs(0.5);
          frame_mean[v][r] = g_frames.MeanMs();
        }
      }
    }
  }
  Renderer_TimeFallingPass(s->renderer, false);
  desc->features = features;
  desc->model = model;
  desc->particles_per_ml = per_ml;
  auto median_of = [](double* v) {
    std::sort(v, v + kRounds);
    return v[kRounds / 2];
  };
  double med[kVariants], mean[kVariants], fall[kVariants][4];
  for (int v = 0; v < kVariants; ++v) {
    med[v] = median_of(frame_median[v]);
    mean[v] = median_of(frame_mean[v]);
    for (int c = 0; c < 4; ++c) fall[v][c] = median_of(falling[v][c]);
  }
  printf("compare-models %s %dx%d (%s), conventional at N = %d/mL: %d rounds, in turn\n",
         desc->name, platform.width, platform.height, platform.name, s->o->compare_per_ml, kRounds);
  printf("  %-17s %12s %11s %7s   %s\n", "", "frame median", "frame mean", "fps",
         "falling liquid, us per frame = steps + geometry + pass");
  for (int v = 0; v < kVariants; ++v) {
    printf("  %-17s %9.3f ms %8.3f ms %7.1f   %6.1f = %5.1f + %5.1f + %5.1f\n", names[v], med[v],
           mean[v], mean[v] > 0 ? 1000.0 / mean[v] : 0.0, fall[v][0], fall[v][1], fall[v][2],
           fall[v][3]);
  }
  for (int v = 0; v < 2; ++v) {
    printf("  conventional / %-16s full frame %.2fx (median) %.2fx (mean); falling liquid %.2fx\n",
           names[v], med[v] > 0 ? med[2] / med[v] : 0.0, mean[v] > 0 ? mean[2] / mean[v] : 0.0,
           fall[v][0] > 0 ? fall[2][0] / fall[v][0] : 0.0);
  }
  return 0;
}

}  // namespace
}  // namespace shizuku

int main(int argc, char** argv) {
  using namespace shizuku;
  setvbuf(stdout, nullptr, _IOLBF, 0);
  static Options o;
  o = ParseArgs(argc, argv);
  static SceneDesc desc;
  char message[512];
  if (!Scene_LoadArg(o.scene, &desc, message, sizeof message)) {
    fprintf(stderr, "shizuku-demo: %s\n", message);
    return 2;
  }
  if (o.model != nullptr) {
    desc.model = strcmp(o.model, "conventional") == 0 ? ModelKind::kConventional : ModelKind::kKey;
  }
  static Session s;
  s.o = &o;
  s.desc = &desc;
  s.hud = o.hud;
  s.calibration = o.calibration;
  Control_Init(&s.control, desc);
  if (o.input != nullptr) {
    if (!InputLogReader_Open(&s.reader, o.input, message, sizeof message)) {
      fprintf(stderr, "shizuku-demo: %s\n", message);
      return 2;
    }
    s.replay = true;
    // The writer's note says which scene it recorded: replaying it on another is allowed (a
    // log of taps fits any scene with a tap) but is worth a word.
    char scene[64] = "";
    if (sscanf(s.reader.info, "scene %63s", scene) == 1 && strcmp(scene, desc.name) != 0) {
      fprintf(stderr, "shizuku-demo: %s was recorded on scene '%s', replaying on '%s'\n", o.input,
              scene, desc.name);
    }
  }

  PlatformOptions po;
  po.width = o.width;
  po.height = o.height;
  char title[128];
  snprintf(title, sizeof title, "shizuku-demo: %s", desc.name);
  po.title = title;
  po.samples = o.msaa;
  static Platform platform;
  char error[512];
  const char* want = o.bench ? "headless" : o.platform;
  bool opened = false;
  if (strcmp(want, "auto") == 0) {
    const char* display = getenv("DISPLAY");
    if (display != nullptr && display[0] != 0) {
      opened = Platform_OpenX11(po, &platform, error, sizeof error);
      if (!opened) fprintf(stderr, "shizuku-demo: no window (%s): running headless\n", error);
    }
    want = "headless";
  }
  if (!opened) {
    if (strcmp(want, "x11") == 0) {
      opened = Platform_OpenX11(po, &platform, error, sizeof error);
    } else if (strcmp(want, "drm") == 0) {
      opened = Platform_OpenDrm(po, &platform, error, sizeof error);
    } else {
      opened = Platform_OpenSurfaceless(po, &platform, error, sizeof error);
    }
    if (!opened) {
      fprintf(stderr, "shizuku-demo: %s\n", error);
      return 1;
    }
  }
  s.platform = &platform;
  if (o.msaa > 0 && platform.samples < o.msaa) {
    printf("shizuku-demo: --msaa %d: %s gives %d samples\n", o.msaa, platform.name,
           platform.samples);
  }
  s.headless = strcmp(platform.name, "surfaceless") == 0;
  if (s.headless && (o.touch != nullptr || o.tracker != nullptr)) {
    fprintf(stderr,
            "shizuku-demo: --touch and --tracker need a live run (a window or drm); a headless "
            "run takes its input from --input\n");
    platform.close(&platform);
    return 2;
  }
  // The renderer sizes its falling-liquid buffer for the conventional model (m switches to
  // it) at the N the run will use.
  RenderRun run{};
  run.particles_per_ml = o.compare_per_ml;
  s.renderer = Renderer_Create(desc, RenderConfig_ForRun(desc, run), error, sizeof error);
  if (s.renderer == nullptr) {
    fprintf(stderr, "shizuku-demo: %s\n", error);
    platform.close(&platform);
    return 1;
  }
  *Renderer_Layers(s.renderer) = o.layers;
  Camera* cam = Renderer_Camera(s.renderer);
  *cam = Render_DefaultCamera(desc, platform.width, platform.height);
  s.target = cam->target;
  const V3 d = cam->eye - cam->target;
  s.distance = V3_Length(d);
  s.pitch = std::asin(d.y / s.distance);
  s.yaw = std::atan2(d.x, d.z);

  const char* dir = o.out;
  if (dir == nullptr && s.headless && !o.bench) dir = "shizuku-frames";
  if (dir != nullptr) {
    if (!MakeDirs(dir, error, sizeof error)) {
      fprintf(stderr, "shizuku-demo: %s\n", error);
      return 1;
    }
    char* real = realpath(dir, nullptr);
    snprintf(s.dir, sizeof s.dir, "%s", real != nullptr ? real : dir);
    free(real);
    if (s.headless) {
      g_contact.tile_w = platform.width / 2;
      g_contact.tile_h = platform.height / 2;
      g_contact.pixels = static_cast<uint8_t*>(
          calloc(static_cast<size_t>(g_contact.tile_w) * g_contact.tile_h * kContactTiles * 3, 1));
    }
  }
  if (o.record != nullptr) {
    char info[160];
    snprintf(info, sizeof info, "scene %s real %s step_hz %d", desc.name, o.real, desc.step_hz);
    if (!InputLogWriter_Open(&s.log, o.record, info, error, sizeof error)) {
      fprintf(stderr, "shizuku-demo: --record: %s\n", error);
      return 2;
    }
  }
  if (o.touch != nullptr) {
    if (!TouchDevice_Open(&s.touch, o.touch, error, sizeof error)) {
      fprintf(stderr, "shizuku-demo: %s\n", error);
      return 2;
    }
    TouchGesture_Init(&s.gesture, s.touch.axes);
    s.touch_open = true;
  }
  if (o.tracker != nullptr) {
    if (!TrackerDevice_Open(&s.tracker, o.tracker, o.tracker_config, NowNs() / 1000000, error,
                            sizeof error)) {
      if (s.tracker.path[0] == 0 || s.tracker.not_a_line) {
        fprintf(stderr, "shizuku-demo: %s\n", error);
        return 2;
      }
      fprintf(stderr, "shizuku-demo: %s; will keep trying\n", error);
    }
    s.tracker_open = true;
  }
  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);

  int rc;
  if (o.compare_per_ml > 0) {
    rc = CompareModels(&s, &desc, platform);
  } else if (strcmp(o.real, "float") == 0) {
    rc = Run<float>(&s);
  } else if (strcmp(o.real, "double") == 0) {
    rc = Run<double>(&s);
  } else {
    rc = Run<Fixed>(&s);
  }
  if (s.log.file != nullptr && !InputLogWriter_Close(&s.log)) {
    fprintf(stderr, "shizuku-demo: --record: cannot write %s\n", o.record);
    rc = rc != 0 ? rc : 1;
  }
  if (o.record != nullptr) printf("input log: %s\n", o.record);
  if (s.written > 0) {
    printf("frames: %s/frame_0000.png .. frame_%04d.png (%d files, %dx%d)\n", s.dir, s.written - 1,
           s.written, platform.width, platform.height);
  }
  if (g_contact.pixels != nullptr && g_contact.filled > 0) {
    char path[1100];
    snprintf(path, sizeof path, "%s/contact.png", s.dir);
    const int tiles = g_contact.filled < kContactTiles ? g_contact.filled : kContactTiles;
    const int rows = tiles > 4 ? 2 : 1;
    if (Png_WriteRgb(path, g_contact.pixels, 4 * g_contact.tile_w, rows * g_contact.tile_h, error,
                     sizeof error)) {
      printf(
          "contact sheet: %s (%d frames: the first, the last, and between them the most liquid in "
          "the air)\n",
          path, tiles);
    } else {
      fprintf(stderr, "shizuku-demo: %s\n", error);
      rc = rc != 0 ? rc : 1;
    }
  }
  if (s.replay) InputLogReader_Close(&s.reader);
  if (s.touch_open) TouchDevice_Close(&s.touch);
  if (s.tracker_open) TrackerDevice_Close(&s.tracker);
  Renderer_Destroy(s.renderer);
  platform.close(&platform);
  free(g_contact.pixels);
  free(g_rgb);
  return rc;
}
