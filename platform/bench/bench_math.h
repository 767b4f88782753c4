// `shizuku-bench math`: the accuracy sweep and the cost of the core's scalar math.
#pragma once

namespace shizuku {
namespace bench {

/// Runs `shizuku-bench math [--csv FILE] [--md FILE] [--full]`; argv holds the options only.
/// Returns the exit status (2 for a bad command line).
int RunMath(int argc, char** argv);

}  // namespace bench
}  // namespace shizuku
