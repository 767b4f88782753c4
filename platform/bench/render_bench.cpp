// shizuku-render-bench: what a frame costs the GPU, pass by pass, and the glass drawn as
// before against after the liquid (RenderLayers::glass_after_liquid off, then on), in one
// process, in turn.
//
// For each size and scene the world (Fixed) is stepped through the scene's duration and
// stopped at --moments evenly spread moments. At each moment the same frame is drawn:
//  * --rounds times each way, the order alternating (before, lean / lean, before), each draw
//    from its first GL call to a glFinish after it (EGL surfaceless pbuffer, no read-back):
//    the frame's median and mean of each way, and their ratio;
//  * once more each way per round with a glFinish as every pass begins (Renderer_SetPassHook):
//    each pass's time (its sum over a frame's containers), medians over the moments and rounds;
//  * once each way per counted pass into a framebuffer with a stencil buffer
//    (render_count.h): the fragments each pass shades, and the frame's total (a GPU's cost
//    tracks them: fragments shaded and blended).
// The heads-up text is a fixed block the size of the demo's (7 lines).
//
//   shizuku-render-bench [--scenes lab,heavy-pour,flask-pour] [--sizes 780x1688,1280x720]
//                        [--moments 12] [--rounds 5]
#include <GLES2/gl2.h>

#include <cstdio>
#include <cstring>
#include <new>
#include <vector>

#include "platform/bench/render_count.h"
#include "platform/common/cli.h"
#include "platform/common/png_write.h"
#include "platform/common/scene_load.h"
#include "platform/common/stats.h"
#include "platform/display/display.h"
#include "render_gles/render_frame.h"
#include "render_gles/renderer.h"
#include "shizuku/world.h"

namespace shizuku {
namespace {

constexpr int kMaxScenes = 16, kMaxSizes = 8;
constexpr int kWays = 2;  // 0: the glass as before, 1: lean
const char* const kWayNames[kWays] = {"glass as before", "glass lean"};

struct Options {
  const char* scenes[kMaxScenes];
  int scene_count = 0;
  int width[kMaxSizes], height[kMaxSizes];
  int size_count = 0;
  int moments = 12;
  int rounds = 5;
  bool frames_only = false;        ///< --frames-only: no pass timing, no fragment counts
  const char* pictures = nullptr;  ///< --pictures DIR: each way's frame at the middle moment
};

// "a,b,c" into `out` (pointers into a static copy); false past `most` or on an empty item.
int SplitList(const char* text, char* copy, size_t copy_size, const char** out, int most) {
  snprintf(copy, copy_size, "%s", text);
  int n = 0;
  for (char* p = copy; *p != 0;) {
    char* comma = strchr(p, ',');
    if (comma != nullptr) *comma = 0;
    if (*p == 0 || n == most) return -1;
    out[n++] = p;
    if (comma == nullptr) break;
    p = comma + 1;
  }
  return n;
}

Options ParseOptions(int argc, char** argv) {
  enum { kScenes = 1000, kSizes, kMoments, kRounds, kFramesOnly, kPictures, kHelp = 'h' };
  static const option kOptions[] = {{"scenes", required_argument, nullptr, kScenes},
                                    {"sizes", required_argument, nullptr, kSizes},
                                    {"moments", required_argument, nullptr, kMoments},
                                    {"rounds", required_argument, nullptr, kRounds},
                                    {"frames-only", no_argument, nullptr, kFramesOnly},
                                    {"pictures", required_argument, nullptr, kPictures},
                                    {"help", no_argument, nullptr, kHelp},
                                    {nullptr, 0, nullptr, 0}};
  Options o;
  static char scene_text[1024], size_text[256];
  const char* sizes[kMaxSizes];
  o.scene_count =
      SplitList("lab,heavy-pour,flask-pour", scene_text, sizeof scene_text, o.scenes, kMaxScenes);
  int size_count = SplitList("780x1688,1280x720", size_text, sizeof size_text, sizes, kMaxSizes);
  CommandLine cl("shizuku-render-bench", argc, argv, kOptions);
  for (int c; (c = cl.Next()) != -1;) {
    if (c == kScenes) {
      o.scene_count = SplitList(cl.value(), scene_text, sizeof scene_text, o.scenes, kMaxScenes);
      if (o.scene_count <= 0) cl.FailValue("a comma-separated list of scenes");
    } else if (c == kSizes) {
      size_count = SplitList(cl.value(), size_text, sizeof size_text, sizes, kMaxSizes);
      if (size_count <= 0) cl.FailValue("a comma-separated list of WxH");
    } else if (c == kMoments) {
      o.moments = static_cast<int>(cl.Long(1, 1000));
    } else if (c == kRounds) {
      o.rounds = static_cast<int>(cl.Long(1, 100));
    } else if (c == kFramesOnly) {
      o.frames_only = true;
    } else if (c == kPictures) {
      o.pictures = cl.value();
    } else {
      printf(
          "usage: shizuku-render-bench [--scenes LIST] [--sizes WxH,...] [--moments N] "
          "[--rounds N] [--frames-only] [--pictures DIR]\n"
          "  the glass drawn as before against lean, per scene and size: frame ms (median,\n"
          "  mean, ratio), each pass's ms and fragments shaded (headless EGL, llvmpipe here)\n");
      exit(0);
    }
  }
  if (cl.operand_count() > 0) cl.Fail("unexpected argument '%s'", cl.operand(0));
  for (int i = 0; i < size_count; ++i) {
    if (!Cli_ParseSize(sizes[i], 16, 4096, &o.width[i], &o.height[i]))
      cl.Fail("--sizes: '%s' is not WxH with 16..4096 pixels each way", sizes[i]);
  }
  o.size_count = size_count;
  return o;
}

// The pass hook of the timed runs: a glFinish as each pass begins, the time since the last
// one charged to the pass that ended.
struct PassTimes {
  int64_t last_ns;
  RenderPass current;
  double ms[kRenderPassCount];
};

void TimeHook(void* user, RenderPass pass) {
  PassTimes* t = static_cast<PassTimes*>(user);
  glFinish();
  const int64_t now = MonotonicNs();
  if (pass != RenderPass::kClear) {
    t->ms[static_cast<int>(t->current)] += static_cast<double>(now - t->last_ns) / 1e6;
  }
  t->current = pass;
  t->last_ns = now;
}

// What one scene at one size gave, each way.
struct Figures {
  std::vector<double> frame_ms[kWays];
  std::vector<double> pass_ms[kWays][kRenderPassCount];
  bool pass_seen[kRenderPassCount];
  double fragments[kWays][kRenderPassCount];  // sums over the moments
  double fragments_total[kWays];
  double covered[kWays];
  int most[kWays];
  int moments;
  char pictures[1024];  // --pictures: what was written and how far apart the two are
};

void Draw(Renderer* r, const RenderFrame& f, int way, int w, int h) {
  Renderer_Layers(r)->glass_after_liquid = way == 1;
  Renderer_Draw(r, f, w, h);
}

// A frame drawn and finished one way: a function per way, so that a profiler's inclusive
// cost of each is that way's whole frame (with LP_NUM_THREADS=0 llvmpipe rasterises inside
// glFinish, on this thread: `valgrind --tool=callgrind` then counts every instruction).
__attribute__((noinline)) void FrameGlassAsBefore(Renderer* r, const RenderFrame& f, int w, int h) {
  Draw(r, f, 0, w, h);
  glFinish();
}
__attribute__((noinline)) void FrameGlassLean(Renderer* r, const RenderFrame& f, int w, int h) {
  Draw(r, f, 1, w, h);
  glFinish();
}

// One moment's frame, measured every way (Figures above).
void MeasureMoment(Renderer* r, const RenderFrame& f, int w, int h, const Options& o,
                   FragmentCounter* counter, Figures* fig) {
  for (int way = 0; way < kWays; ++way) {  // warm: llvmpipe compiles state variants on use
    Draw(r, f, way, w, h);
    glFinish();
  }
  for (int round = 0; round < o.rounds; ++round) {
    for (int k = 0; k < kWays; ++k) {
      const int way = (k + round) % kWays;
      const int64_t t0 = MonotonicNs();
      (way == 0 ? FrameGlassAsBefore : FrameGlassLean)(r, f, w, h);
      fig->frame_ms[way].push_back(static_cast<double>(MonotonicNs() - t0) / 1e6);
    }
    if (o.frames_only) continue;
    for (int k = 0; k < kWays; ++k) {
      const int way = (k + round) % kWays;
      PassTimes t{};
      bool seen[kRenderPassCount] = {};
      struct Both {
        PassTimes* t;
        bool* seen;
      } both{&t, seen};
      Renderer_SetPassHook(
          r,
          [](void* user, RenderPass pass) {
            Both* b = static_cast<Both*>(user);
            if (pass != RenderPass::kEnd) b->seen[static_cast<int>(pass)] = true;
            TimeHook(b->t, pass);
          },
          &both);
      Draw(r, f, way, w, h);
      Renderer_SetPassHook(r, nullptr, nullptr);
      for (int p = 0; p < kRenderPassCount; ++p) {
        if (!seen[p]) continue;
        fig->pass_seen[p] = true;
        fig->pass_ms[way][p].push_back(t.ms[p]);
      }
    }
  }
  if (counter == nullptr) return;
  for (int way = 0; way < kWays; ++way) {
    for (int p = 0; p < kRenderPassCount; ++p) {
      if (p == static_cast<int>(RenderPass::kClear) || p == static_cast<int>(RenderPass::kUpload))
        continue;
      for (int q = 0; q < kRenderPassCount; ++q) counter->counted[q] = q == p;
      FragmentCounter_Begin(counter, r);
      Draw(r, f, way, w, h);
      fig->fragments[way][p] +=
          static_cast<double>(FragmentCounter_End(counter, r, nullptr, nullptr));
    }
    for (bool& c : counter->counted) c = true;
    FragmentCounter_Begin(counter, r);
    Draw(r, f, way, w, h);
    uint64_t covered = 0;
    int most = 0;
    fig->fragments_total[way] +=
        static_cast<double>(FragmentCounter_End(counter, r, &covered, &most));
    fig->covered[way] += static_cast<double>(covered);
    fig->most[way] = most > fig->most[way] ? most : fig->most[way];
  }
}

void Print(const char* scene, int w, int h, const Options& o, const Figures& fig, bool counted) {
  printf("\n%s %dx%d: %d moments x %d rounds, the two ways in turn\n", scene, w, h, fig.moments,
         o.rounds);
  printf("  %-16s %10s %10s %14s %16s\n", "", "frame med", "mean", "fragments", "frags/pixel");
  double med[kWays], frag[kWays];
  for (int way = 0; way < kWays; ++way) {
    med[way] = Median(fig.frame_ms[way]);
    frag[way] = fig.fragments_total[way] / fig.moments;
    printf("  %-16s %7.3f ms %7.3f ms", kWayNames[way], med[way], Mean(fig.frame_ms[way]));
    if (counted) {
      printf(" %14.0f %16.2f", frag[way], frag[way] / (static_cast<double>(w) * h));
    }
    putchar('\n');
  }
  printf("  before / lean    %7.2fx    %7.2fx", med[0] / med[1],
         Mean(fig.frame_ms[0]) / Mean(fig.frame_ms[1]));
  if (counted) printf(" %13.2fx", frag[0] / frag[1]);
  putchar('\n');
  if (o.frames_only) {
    fputs(fig.pictures, stdout);
    return;
  }
  printf("  per pass (a glFinish as each begins), ms median; fragments a frame\n");
  printf("  %-12s %9s %9s %12s %12s\n", "pass", "before", "lean", "before", "lean");
  for (int p = 0; p < kRenderPassCount; ++p) {
    if (!fig.pass_seen[p]) continue;
    printf("  %-12s %9.3f %9.3f", RenderPass_Name(static_cast<RenderPass>(p)),
           Median(fig.pass_ms[0][p]), Median(fig.pass_ms[1][p]));
    if (counted && p != static_cast<int>(RenderPass::kClear) &&
        p != static_cast<int>(RenderPass::kUpload)) {
      printf(" %12.0f %12.0f", fig.fragments[0][p] / fig.moments,
             fig.fragments[1][p] / fig.moments);
    }
    putchar('\n');
  }
  fputs(fig.pictures, stdout);
}

// --pictures: the frame drawn each way into DIR/SCENE-WxH-before.png and -lean.png, and how
// far apart they are (the largest difference in a channel, the pixels differing by more than
// 8 and by more than 24).
bool WritePictures(Renderer* r, const RenderFrame& f, const Platform& display, const char* scene,
                   const char* dir, Figures* fig) {
  const int w = display.width, h = display.height;
  std::vector<uint8_t> rgb[kWays];
  for (int way = 0; way < kWays; ++way) {
    rgb[way].resize(static_cast<size_t>(w) * h * 3);
    Draw(r, f, way, w, h);
    glFinish();
    Platform display_copy = display;
    if (!display_copy.read_rgb(&display_copy, rgb[way].data())) return false;
    char path[1024], error[512];
    snprintf(path, sizeof path, "%s/%s-%dx%d-%s.png", dir, scene, w, h,
             way == 0 ? "before" : "lean");
    if (!Png_WriteRgb(path, rgb[way].data(), w, h, error, sizeof error)) {
      fprintf(stderr, "shizuku-render-bench: %s\n", error);
      return false;
    }
  }
  int most = 0;
  long over8 = 0, over24 = 0;
  for (size_t i = 0; i < rgb[0].size(); i += 3) {
    int d = 0;
    for (int k = 0; k < 3; ++k) {
      const int e = rgb[0][i + k] > rgb[1][i + k] ? rgb[0][i + k] - rgb[1][i + k]
                                                  : rgb[1][i + k] - rgb[0][i + k];
      d = e > d ? e : d;
    }
    most = d > most ? d : most;
    over8 += d > 8;
    over24 += d > 24;
  }
  snprintf(fig->pictures, sizeof fig->pictures,
           "  pictures %s/%s-%dx%d-{before,lean}.png: largest difference %d, %ld pixels over 8, "
           "%ld over 24\n",
           dir, scene, w, h, most, over8, over24);
  return true;
}

const char* HudText(const char* scene) {
  static char text[512];
  snprintf(text, sizeof text,
           "%s  t 4.00 s  fixed  key\nheadless  step 240 of 60 Hz\nbeaker     231.0 mL\n"
           "glass        0.0 mL\ntank        69.0 mL\nfalling 0.0 mL  table 0.0 mL\n"
           "fps 600.0  frame 1.60 ms  step 20 us",
           scene);
  return text;
}

// One scene at the open display's size: the world stepped to each moment, measured there.
bool RunScene(const char* name, const Platform& display, const Options& o) {
  SceneDesc scene;
  char message[512];
  if (!Scene_LoadArg(name, &scene, message, sizeof message)) {
    fprintf(stderr, "shizuku-render-bench: %s\n", message);
    return false;
  }
  const size_t bytes = World<Fixed>::BufferBytes(scene);
  unsigned char* buffer = new (std::nothrow) unsigned char[bytes + 64];
  static World<Fixed> world;
  if (buffer == nullptr || world.Init(scene, buffer, bytes + 64) != WorldError::kOk) {
    fprintf(stderr, "shizuku-render-bench: %s: the world could not be made\n", name);
    delete[] buffer;
    return false;
  }
  RenderRun run{};
  run.key_only = true;
  Renderer* r = Renderer_Create(scene, RenderConfig_ForRun(scene, run), message, sizeof message);
  if (r == nullptr) {
    fprintf(stderr, "shizuku-render-bench: %s\n", message);
    delete[] buffer;
    return false;
  }
  const int w = display.width, h = display.height;
  *Renderer_Camera(r) = Render_DefaultCamera(scene, w, h);
  FragmentCounter counter;
  const bool counted =
      !o.frames_only && FragmentCounter_Init(&counter, w, h, message, sizeof message);
  if (!counted && !o.frames_only) printf("%s\n", message);
  static Figures fig;
  fig = Figures{};
  static RenderFrame frame;
  static RenderDyeGrids grids;
  PuddleState puddle;
  PuddleState_Init(&puddle, scene);
  const int64_t total =
      static_cast<int64_t>(static_cast<double>(scene.duration.e6) / 1e6 * scene.step_hz + 0.5);
  int64_t step = 0;
  for (int k = 0; k < o.moments; ++k) {
    // The moments at (k + 1/2) / moments of the run: none at the very start.
    const int64_t target = (2 * k + 1) * total / (2 * o.moments);
    for (; step < target; ++step) world.Step();
    MeshBuffer mesh = Renderer_EnvelopeBuffer(r);
    frame = RenderFrame{};
    RenderFrame_FromWorld(world, &mesh, &puddle, &frame, Renderer_Camera(r), &grids);
    frame.selected = -1;
    frame.hud = HudText(scene.name);
    MeasureMoment(r, frame, w, h, o, counted ? &counter : nullptr, &fig);
    if (o.pictures != nullptr && k == o.moments / 2 &&
        !WritePictures(r, frame, display, scene.name, o.pictures, &fig)) {
      Renderer_Destroy(r);
      delete[] buffer;
      return false;
    }
    ++fig.moments;
  }
  const unsigned error = Renderer_GlError();
  Print(scene.name, w, h, o, fig, counted);
  if (counted) FragmentCounter_Destroy(&counter);
  Renderer_Destroy(r);
  delete[] buffer;
  if (error != 0) {
    fprintf(stderr, "shizuku-render-bench: %s: GL error 0x%x\n", name, error);
    return false;
  }
  return true;
}

}  // namespace
}  // namespace shizuku

int main(int argc, char** argv) {
  using namespace shizuku;
  setvbuf(stdout, nullptr, _IOLBF, 0);
  const Options o = ParseOptions(argc, argv);
  for (int s = 0; s < o.size_count; ++s) {
    PlatformOptions po;
    po.width = o.width[s];
    po.height = o.height[s];
    Platform display;
    char error[256];
    if (!Platform_OpenSurfaceless(po, &display, error, sizeof error)) {
      fprintf(stderr, "shizuku-render-bench: %s\n", error);
      return 1;
    }
    if (s == 0) {
      printf("shizuku-render-bench on %s (%s)\n",
             reinterpret_cast<const char*>(glGetString(GL_RENDERER)), display.name);
    }
    for (int i = 0; i < o.scene_count; ++i) {
      if (!RunScene(o.scenes[i], display, o)) {
        display.close(&display);
        return 1;
      }
    }
    display.close(&display);
  }
  return 0;
}
