// shizuku-bench: side-by-side measurements of the engine, one subcommand each.
//
//   shizuku-bench math [--csv FILE] [--md FILE] [--full]
//
// A subcommand is one row of kCommands below: a name, a function that takes the remaining
// arguments, and a line of usage text.
#include <cstdio>
#include <cstring>

#include "platform/bench/bench_math.h"
#include "platform/bench/bench_metaballs.h"
#include "platform/bench/bench_models.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int argc, char** argv);  ///< argv[0] is the name, then its arguments
  const char* usage;
};

constexpr Command kCommands[] = {
    {"math", shizuku::bench::RunMath,
     "math [--csv FILE] [--md FILE] [--full]   accuracy and cost of the scalar math"},
    {"models", shizuku::bench::RunModels,
     "models [--csv FILE] [--real fixed|float|double] [--rounds N] [--quick]\n"
     "      key particles (with/without splashes) vs conventional N=10/40 on lab, heavy-pour"},
    {"scalars", shizuku::bench::RunScalars,
     "scalars [--csv FILE] [--rounds N] [--quick]\n"
     "      fixed vs float vs double: step time and errors against a fine double reference"},
    {"knobs", shizuku::bench::RunKnobs,
     "knobs [--csv FILE] [--svg FILE] [--real fixed|float|double] [--rounds N] [--quick]\n"
     "      cost against error of each quality knob, Pareto plot"},
    {"waves", shizuku::bench::RunWaves,
     "waves [--csv FILE] [--svg FILE] [--rounds N] [--quick]\n"
     "      surface waves: each knob's cost against the closed-form errors, fixed/float/double;\n"
     "      lab with and without waves"},
    {"dyes", shizuku::bench::RunDyes,
     "dyes [--csv FILE] [--svg FILE] [--rounds N] [--quick]\n"
     "      dye grids: each knob's cost against the colour and spreading errors on dye-mix,\n"
     "      fixed/float/double; lab with and without color"},
    {"chemistry", shizuku::bench::RunChemistry,
     "chemistry [--csv FILE] [--svg FILE] [--rounds N] [--quick]\n"
     "      the pH: one solve's cost per mixture and type, how often ph-lab solves, lab without\n"
     "      solutes; ph-lab's titration curves against the analytic charge balance"},
    {"parts", shizuku::bench::RunParts,
     "parts [--csv FILE] [--rounds N] [--quick]\n"
     "      concave vessels: the volume each glassware profile keeps at tilts 0..180 against\n"
     "      the profile's volume below its sill or rim; what flask-pour's flows cost"},
    {"metaballs", shizuku::bench::RunMetaballs,
     "metaballs [--csv FILE] [--real fixed|float|double] [--quick]\n"
     "      marching cubes at 0.75/1/2 mm cells beside the envelope and the quads on lab,\n"
     "      heavy-pour: geometry us, triangles, enclosed volume over the liquid"},
    {"phases", shizuku::bench::RunPhases,
     "phases [--csv FILE] [--real fixed|float|double] [--rounds N] [--quick]\n"
     "      where a step's time goes, phase by phase: key (alone, splashes, groups) and\n"
     "      conventional N=40 on lab, heavy-pour; the falling liquid's own cost and ratios"},
    {"memory", shizuku::bench::RunMemory,
     "memory [--csv FILE]   bytes of every built-in scene's world, per type and profile"},
    {"all", shizuku::bench::RunAll,
     "all [--out DIR] [--quick] [--rounds N]\n"
     "      models, phases, scalars, knobs and memory (not waves); CSV + knobs.svg into DIR\n"
     "      (docs/data), the issue's targets"},
};

void Usage(FILE* out) {
  std::fprintf(out, "usage: shizuku-bench COMMAND [OPTIONS]\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %s\n", c.usage);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    Usage(stderr);
    return 2;
  }
  if (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    Usage(stdout);
    return 0;
  }
  for (const Command& c : kCommands) {
    if (std::strcmp(argv[1], c.name) == 0) return c.run(argc - 1, argv + 1);
  }
  std::fprintf(stderr, "shizuku-bench: unknown command '%s' (--help lists them)\n", argv[1]);
  return 2;
}
