// shizuku-sim's command line (getopt_long through platform/common/cli.h).
#pragma once

namespace shizuku {

struct SimOptions {
  const char* scene = nullptr;
  double seconds = -1;  // < 0: the scene's duration
  const char* model = nullptr;
  const char* real = "fixed";
  bool json = false;
  const char* trace = nullptr;
  bool loop = false;
  int per_ml = 0;           // 0: the scene's particles_per_ml
  double stream_shed = -1;  // < 0: the scene's stream_shed (splashes along the stream)
};

/// Reads the command line; --list, --print and --help print and exit 0, any mistake is one
/// line on standard error and exit 2.
SimOptions Sim_ParseArgs(int argc, char** argv);

}  // namespace shizuku
