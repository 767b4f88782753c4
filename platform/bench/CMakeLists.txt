# shizuku-bench: side-by-side measurements; `shizuku-bench math` is the accuracy sweep and
# cost of the scalar math (docs/accuracy.md). Subcommands are rows of bench_main.cpp's table.
add_executable(shizuku-bench bench_main.cpp bench_math.cpp bench_common.cpp bench_models.cpp
  bench_scalars.cpp bench_knobs.cpp bench_svg.cpp bench_waves.cpp wave_experiments.cpp
  bench_dyes.cpp bench_chemistry.cpp bench_parts.cpp bench_metaballs.cpp)
target_link_libraries(shizuku-bench PRIVATE shizuku_common shizuku_core)
