// shizuku-sim's command line (sim_options.h).
#include "platform/sim/sim_options.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "platform/common/cli.h"
#include "shizuku/scene.h"

namespace shizuku {
namespace {

constexpr const char* kUsage =
    "usage: shizuku-sim SCENE [--seconds S] [--model key|conventional] "
    "[--real fixed|float|double] [--json] [--trace CSV] [--loop]\n"
    "       [--particles-per-ml N] [--stream-shed F]\n"
    "       shizuku-sim --list\n"
    "       shizuku-sim --print NAME\n"
    "SCENE is a scene file or the name of a built-in scene. --print writes a built-in\n"
    "scene's text (a scene file) to standard output: a start for a scene of your own.\n"
    "--loop replays the scene's script (tracks, tap schedules) every `duration` seconds,\n"
    "so that --seconds can run it for any length of time. --stream-shed F (0..0.5, with\n"
    "features = splash) throws F of the stream's volume off as droplets where it breaks up\n"
    "or thins (the scene's stream_shed).\n";

enum : int {
  kList = 256,
  kPrint,
  kSeconds,
  kModel,
  kReal,
  kJson,
  kPerMl,
  kLoop,
  kTrace,
  kInput,
  kRecord,
  kStreamShed
};
const option kOptions[] = {{"list", no_argument, nullptr, kList},
                           {"print", required_argument, nullptr, kPrint},
                           {"help", no_argument, nullptr, 'h'},
                           {"seconds", required_argument, nullptr, kSeconds},
                           {"model", required_argument, nullptr, kModel},
                           {"real", required_argument, nullptr, kReal},
                           {"json", no_argument, nullptr, kJson},
                           {"particles-per-ml", required_argument, nullptr, kPerMl},
                           {"loop", no_argument, nullptr, kLoop},
                           {"trace", required_argument, nullptr, kTrace},
                           {"input", required_argument, nullptr, kInput},
                           {"record", required_argument, nullptr, kRecord},
                           {"stream-shed", required_argument, nullptr, kStreamShed},
                           {nullptr, 0, nullptr, 0}};
const char* const kModels[] = {"key", "conventional", nullptr};
const char* const kReals[] = {"fixed", "float", "double", nullptr};

// --print NAME: the built-in scene's text, byte for byte (it parses back to the same scene).
[[noreturn]] void PrintBuiltin(const CommandLine& cl) {
  for (int k = 0; k < Scene_BuiltinCount(); ++k) {
    if (strcmp(cl.value(), Scene_BuiltinName(k)) == 0) {
      const bool ok = fputs(Scene_BuiltinText(k), stdout) >= 0 && fflush(stdout) == 0;
      if (!ok) cl.Fail("--print: cannot write the scene: %s", strerror(errno));
      exit(0);
    }
  }
  cl.FailValue("a built-in scene (--list names them)");
}

}  // namespace

SimOptions Sim_ParseArgs(int argc, char** argv) {
  SimOptions o;
  CommandLine cl("shizuku-sim", argc, argv, kOptions);
  for (int c; (c = cl.Next()) != -1;) {
    switch (c) {
      case kList:
        for (int k = 0; k < Scene_BuiltinCount(); ++k) printf("%s\n", Scene_BuiltinName(k));
        exit(0);
      case kPrint:
        PrintBuiltin(cl);
      case 'h':
        fputs(kUsage, stdout);
        exit(0);
      case kSeconds:
        o.seconds = cl.Double(0, 86400);
        break;
      case kModel:
        o.model = kModels[cl.Word(kModels)];
        break;
      case kReal:
        o.real = kReals[cl.Word(kReals)];
        break;
      case kJson:
        o.json = true;
        break;
      case kPerMl:
        o.per_ml = static_cast<int>(cl.Long(1, 1000));
        break;
      case kLoop:
        o.loop = true;
        break;
      case kTrace:
        o.trace = cl.value();
        break;
      case kStreamShed:
        o.stream_shed = cl.Double(0, 0.5);
        break;
      default:  // kInput, kRecord
        cl.Fail("%s: input logs are not available in this build yet", cl.flag());
    }
  }
  if (cl.operand_count() > 1) {
    cl.Fail("more than one scene given ('%s' and '%s')", cl.operand(0), cl.operand(1));
  }
  if (cl.operand_count() == 0) {
    fputs(kUsage, stderr);
    exit(2);
  }
  o.scene = cl.operand(0);
  return o;
}

}  // namespace shizuku
