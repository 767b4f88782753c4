#include "platform/demo/demo_options.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "platform/common/cli.h"
#include "shizuku/scene.h"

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
    "  --steps N             exactly N steps, as fast as they go (a window or the browser:\n"
    "                        all in the first frame), then stop\n"
    "  --model key|conventional   the falling-liquid model (default: the scene's)\n"
    "  --falling envelope|quads|metaballs   how falling liquid is drawn: the model's own (the\n"
    "                        envelope for key particles, quads for the conventional model;\n"
    "                        default) or metaballs by marching cubes\n"
    "  --mc-cell UM          the marching-cubes cell, micrometres (100..100000, default 1000)\n"
    "  --real fixed|float|double  scalar type of the simulation (default fixed)\n"
    "  --record LOG          write every input command with its step number\n"
    "  --input LOG           replay an input log (live input is then ignored)\n"
    "  --loop                replay the scene's script every `duration` seconds\n"
    "  --bench               headless timing run: one frame per step, no PNG files\n"
    "  --compare-models N    timing runs, in turn (5 rounds): key particles without and with\n"
    "                        splashes (per droplet, and as groups), the conventional model\n"
    "                        at N particles per mL, and both\n"
    "                        models drawn by marching cubes (--mc-cell); full frames and the\n"
    "                        falling liquid's own cost, and their ratios\n"
    "                        (a larger N than the scene takes is refused, naming the largest)\n"
    "  --no-hud              no heads-up text\n"
    "  --layers LIST         draw only these (timing a layer's cost): comma-separated from\n"
    "                        table,taps,puddle,falling,glass,liquid,hud, or none (default: all)\n"
    "  --msaa N              multisampling (0 default)\n"
    "  --touch DEV           an evdev touch screen (/dev/input/eventN)\n"
    "  --touch-replay FILE   a touch screen's evemu recording (.events), fed to the same\n"
    "                        decoder and gestures as --touch at its own timing\n"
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

enum Flag : int {
  kHelp = 'h',
  kHeadless = 256,
  kPlatform,
  kFrames,
  kOut,
  kSize,
  kSeconds,
  kSteps,
  kModel,
  kFalling,
  kMcCell,
  kReal,
  kRecord,
  kInput,
  kLoop,
  kBench,
  kCompareModels,
  kNoHud,
  kLayers,
  kMsaa,
  kTouch,
  kTouchReplay,
  kTracker,
  kTrackerBaud,
  kTrackerUnits,
  kTrackerStation,
  kTrackerOrigin,
  kTrackerScale,
  kTrackerAxes,
  kList,
};

constexpr option kOptions[] = {{"help", no_argument, nullptr, kHelp},
                               {"headless", no_argument, nullptr, kHeadless},
                               {"platform", required_argument, nullptr, kPlatform},
                               {"frames", required_argument, nullptr, kFrames},
                               {"out", required_argument, nullptr, kOut},
                               {"size", required_argument, nullptr, kSize},
                               {"seconds", required_argument, nullptr, kSeconds},
                               {"steps", required_argument, nullptr, kSteps},
                               {"model", required_argument, nullptr, kModel},
                               {"falling", required_argument, nullptr, kFalling},
                               {"mc-cell", required_argument, nullptr, kMcCell},
                               {"real", required_argument, nullptr, kReal},
                               {"record", required_argument, nullptr, kRecord},
                               {"input", required_argument, nullptr, kInput},
                               {"loop", no_argument, nullptr, kLoop},
                               {"bench", no_argument, nullptr, kBench},
                               {"compare-models", required_argument, nullptr, kCompareModels},
                               {"no-hud", no_argument, nullptr, kNoHud},
                               {"layers", required_argument, nullptr, kLayers},
                               {"msaa", required_argument, nullptr, kMsaa},
                               {"touch", required_argument, nullptr, kTouch},
                               {"touch-replay", required_argument, nullptr, kTouchReplay},
                               {"tracker", required_argument, nullptr, kTracker},
                               {"tracker-baud", required_argument, nullptr, kTrackerBaud},
                               {"tracker-units", required_argument, nullptr, kTrackerUnits},
                               {"tracker-station", required_argument, nullptr, kTrackerStation},
                               {"tracker-origin", required_argument, nullptr, kTrackerOrigin},
                               {"tracker-scale", required_argument, nullptr, kTrackerScale},
                               {"tracker-axes", required_argument, nullptr, kTrackerAxes},
                               {"list", no_argument, nullptr, kList},
                               {nullptr, 0, nullptr, 0}};

constexpr const char* kPlatforms[] = {"auto", "x11", "drm", "headless", nullptr};
constexpr const char* kModels[] = {"key", "conventional", nullptr};
constexpr const char* kFallings[] = {"envelope", "quads", "metaballs", nullptr};
constexpr const char* kReals[] = {"fixed", "float", "double", nullptr};
constexpr const char* kUnits[] = {"in", "cm", nullptr};

struct LayerName {
  const char* word;
  bool RenderLayers::*layer;
};
constexpr LayerName kLayerNames[] = {
    {"table", &RenderLayers::table},   {"taps", &RenderLayers::taps},
    {"puddle", &RenderLayers::puddle}, {"falling", &RenderLayers::envelope},
    {"glass", &RenderLayers::glass},   {"liquid", &RenderLayers::liquid},
    {"hud", &RenderLayers::hud}};

// "none", or layer names separated by commas; an empty name ("", "a,,b", "a,") is an error.
RenderLayers ParseLayers(const CommandLine& cl) {
  const char* list = cl.value();
  RenderLayers chosen;
  chosen.table = chosen.taps = chosen.puddle = chosen.envelope = false;
  chosen.glass = chosen.liquid = chosen.hud = false;
  for (const char* p = list; strcmp(list, "none") != 0;) {
    const size_t len = strcspn(p, ",");
    bool known = false;
    for (const LayerName& nm : kLayerNames) {
      if (len == strlen(nm.word) && strncmp(p, nm.word, len) == 0) {
        chosen.*(nm.layer) = true;
        known = true;
      }
    }
    if (!known) cl.FailValue("a comma-separated list of layers (or none)");
    if (p[len] == 0) break;
    p += len + 1;
  }
  return chosen;
}

// X,Y,Z: three numbers as --seconds takes them (Cli_ParseDouble: no space, hex, nan or inf).
void ParseOrigin(const CommandLine& cl, double p[3]) {
  const char* s = cl.value();
  for (int k = 0; k < 3; ++k) {
    char part[64];
    const size_t len = strcspn(s, ",");
    const bool last = k == 2;
    if (len >= sizeof part || (s[len] == ',') == last) {
      cl.FailValue("X,Y,Z (cm, each within +-10000)");
    }
    memcpy(part, s, len);
    part[len] = 0;
    if (!Cli_ParseDouble(part, -10000, 10000, &p[k])) {
      cl.FailValue("X,Y,Z (cm, each within +-10000)");
    }
    s += len + (last ? 0 : 1);
  }
}

void Option(DemoOptions* o, const CommandLine& cl, int c) {
  switch (c) {
    case kHelp:
      fputs(kUsage, stdout);
      exit(0);
    case kList:
      for (int k = 0; k < Scene_BuiltinCount(); ++k) printf("%s\n", Scene_BuiltinName(k));
      exit(0);
    case kHeadless:
      o->platform = "headless";
      break;
    case kPlatform:
      o->platform = kPlatforms[cl.Word(kPlatforms)];
      break;
    case kFrames:
      o->frames = static_cast<int>(cl.Long(1, 1000000));
      break;
    case kOut:
      o->out = cl.value();
      break;
    case kSize:
      cl.Size(16, 8192, &o->width, &o->height);
      break;
    case kSeconds:
      o->seconds = cl.Double(0, 86400);
      break;
    case kSteps:
      o->steps = cl.Long(0, 100000000);
      break;
    case kModel:
      o->model = kModels[cl.Word(kModels)];
      break;
    case kFalling:
      o->metaballs = cl.Word(kFallings) == 2;
      break;
    case kMcCell:
      o->mc_cell_um = static_cast<int>(cl.Long(100, 100000));
      break;
    case kReal:
      o->real = kReals[cl.Word(kReals)];
      break;
    case kRecord:
      o->record = cl.value();
      break;
    case kInput:
      o->input = cl.value();
      break;
    case kLoop:
      o->loop = true;
      break;
    case kBench:
      o->bench = true;
      break;
    case kCompareModels:
      o->compare_per_ml = static_cast<int>(cl.Long(1, 1000));
      o->bench = true;
      break;
    case kNoHud:
      o->hud = false;
      break;
    case kLayers:
      o->layers = ParseLayers(cl);
      break;
    case kMsaa:
      o->msaa = static_cast<int>(cl.Long(0, 16));
      break;
    case kTouch:
      o->touch = cl.value();
      break;
    case kTouchReplay:
      o->touch_replay = cl.value();
      break;
    case kTracker:
      o->tracker = cl.value();
      break;
    case kTrackerBaud:
      o->tracker_config.baud = static_cast<int>(cl.Long(1, 1000000));
      if (Tracker_BaudConstant(o->tracker_config.baud) == 0) {
        cl.FailValue("2400, 4800, 9600, 19200, 38400, 57600 or 115200");
      }
      break;
    case kTrackerUnits:
      o->tracker_config.centimetres = cl.Word(kUnits) == 1;
      break;
    case kTrackerStation:
      o->tracker_config.station = static_cast<int>(cl.Long(1, 4));
      break;
    case kTrackerOrigin:
      ParseOrigin(cl, o->calibration.origin);
      break;
    case kTrackerScale:
      o->calibration.scale = cl.Double(-1000, 1000);
      break;
    case kTrackerAxes:
      if (!Tracker_ParseAxes(cl.value(), o->calibration.axes)) {
        cl.FailValue("three of x,y,z with signs, e.g. y,-z,-x");
      }
      break;
    default:
      break;
  }
}

// The same file by any name (./a.log and a.log, a link): recording would truncate the log
// being replayed.
bool SameFile(const char* a, const char* b) {
  struct stat sa, sb;
  return strcmp(a, b) == 0 || (stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
                               sa.st_ino == sb.st_ino);
}

}  // namespace

DemoOptions DemoOptions_Parse(int argc, char** argv) {
  DemoOptions o;
  CommandLine cl("shizuku-demo", argc, argv, kOptions);
  for (int c; (c = cl.Next()) != -1;) Option(&o, cl, c);
  if (cl.operand_count() > 1) cl.Fail("more than one scene given ('%s')", cl.operand(1));
  if (cl.operand_count() == 1) o.scene = cl.operand(0);
  if (o.record != nullptr && o.input != nullptr && SameFile(o.record, o.input)) {
    cl.Fail("--record and --input name the same file ('%s')", o.record);
  }
  if (o.compare_per_ml > 0 && (o.record != nullptr || o.input != nullptr)) {
    cl.Fail("--compare-models runs the scene many times: it takes no --record or --input");
  }
  return o;
}

}  // namespace shizuku
