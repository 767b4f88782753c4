// The speed/accuracy benchmarks of the liquid model (issue 4): subcommands of shizuku-bench.
//
//   shizuku-bench models  [--csv FILE] [--real fixed|float|double] [--rounds N] [--quick]
//       key particles (without and with splashes) against the conventional model at N = 10
//       and 40 particles per mL, on `lab` and `heavy-pour`: step + mesh time, elements
//       simulated, delivered volumes (bench_models.cpp)
//   shizuku-bench scalars [--csv FILE] [--rounds N] [--quick]
//       Fixed, float and double: step time on `lab` and errors against a fine double
//       reference (bench_scalars.cpp)
//   shizuku-bench knobs   [--csv FILE] [--svg FILE] [--real T] [--rounds N] [--quick]
//       cost against error of each quality knob, with a Pareto plot (bench_knobs.cpp)
//   shizuku-bench waves   [--csv FILE] [--svg FILE] [--rounds N] [--quick]
//       the surface waves' knobs (grid, Courant bound, decay, step rate): cost against the
//       errors of closed-form experiments, Fixed/float/double side by side; waves' cost on
//       lab (bench_waves.cpp)
//   shizuku-bench dyes    [--csv FILE] [--svg FILE] [--rounds N] [--quick]
//       the dye grids' knobs (grid, layers, sweeps) on dye-mix: cost against the colour error
//       and a point release's spreading, Fixed/float/double; color's cost on lab
//       (bench_dyes.cpp)
//   shizuku-bench chemistry [--csv FILE] [--svg FILE] [--rounds N] [--quick]
//       the pH (chemistry.h): one solve's cost per mixture and scalar type, how often ph-lab
//       solves, lab without solutes, ph-lab's titration curves against the analytic charge
//       balance (bench_chemistry.cpp)
//   shizuku-bench memory  [--csv FILE]
//       bytes of every built-in scene's world per scalar type and capacity profile
//   shizuku-bench all     [--out DIR] [--quick]
//       models, scalars, knobs and memory (not waves), CSV + SVG into DIR (default
//       docs/data), and the targets
//
// Every comparison runs its variants in the same process, in turn: interleaved rounds (the
// order reversed every other round). A run is deterministic, so each step's time is taken as
// its median over the rounds (StepwiseMedian), and medians, p99s and means are over those.
// docs/performance.md shows the output and how to reproduce it.
#pragma once

#include <string>
#include <vector>

#include "platform/bench/bench_common.h"

namespace shizuku {
namespace bench {

int RunModels(int argc, char** argv);
int RunScalars(int argc, char** argv);
int RunKnobs(int argc, char** argv);
int RunMemory(int argc, char** argv);
int RunWaves(int argc, char** argv);
int RunDyes(int argc, char** argv);
int RunChemistry(int argc, char** argv);
int RunParts(int argc, char** argv);
int RunPhases(int argc, char** argv);
int RunAll(int argc, char** argv);

/// One of the targets with the measured value beside it.
struct Target {
  std::string what;      ///< "lab with splashes: step median"
  std::string goal;      ///< "<= 20 us"
  std::string measured;  ///< "2.6 us"
  bool pass;
  std::string note;  ///< margin, or by how much and why it is missed
};

/// What a benchmark produced: files' text and the targets it checked.
struct Report {
  std::string csv;
  std::string svg;
  std::vector<Target> targets;
};

/// The benchmarks themselves: print their tables to stdout, fill `report`.
void Models(const Options& o, Report* report);
void Scalars(const Options& o, Report* report);
void Knobs(const Options& o, Report* report);
void Memory(const Options& o, Report* report);
void Waves(const Options& o, Report* report);
void Dyes(const Options& o, Report* report);
void Chemistry(const Options& o, Report* report);
void Parts(const Options& o, Report* report);
void Phases(const Options& o, Report* report);

/// A subcommand's run: parses argv for the flags in `allowed`, checks the output paths
/// (--csv, --svg, or the defaults given), prints the command line and the machine, runs
/// `bench`, prints its time and writes its files. Exit status: 0, or 1 if a file could not
/// be written (2 and a message for bad options or paths).
int RunBench(int argc, char** argv, const char* command, const char* allowed, const char* usage,
             void (*bench)(const Options&, Report*), const char* default_csv = nullptr,
             const char* default_svg = nullptr);

/// Rounds of a timed comparison: --rounds, or 3 with --quick.
inline int RoundsOf(const Options& o) {
  return o.quick && o.rounds == 7 ? 3 : o.rounds;
}

}  // namespace bench
}  // namespace shizuku
