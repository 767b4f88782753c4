# shizuku-bench: side-by-side measurements; `shizuku-bench math` is the accuracy sweep and
# cost of the scalar math (docs/accuracy.md). Subcommands are rows of bench_main.cpp's table.
add_executable(shizuku-bench bench_main.cpp bench_math.cpp bench_common.cpp bench_models.cpp
  bench_scalars.cpp bench_knobs.cpp bench_svg.cpp bench_waves.cpp wave_experiments.cpp
  bench_dyes.cpp bench_chemistry.cpp bench_parts.cpp bench_metaballs.cpp bench_phases.cpp)
target_link_libraries(shizuku-bench PRIVATE shizuku_common shizuku_core)
# shizuku-render-bench: the renderer's passes, timed and their fragments counted, and the
# glass drawn as before against lean (docs/performance.md "The picture around the liquid").
if(SHIZUKU_WITH_GLES AND NOT EMSCRIPTEN)
  add_executable(shizuku-render-bench render_bench.cpp render_count.cpp)
  target_link_libraries(shizuku-render-bench PRIVATE shizuku_display shizuku_common
    shizuku_render shizuku_core)
endif()
