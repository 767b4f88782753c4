# shizuku-demo: the scene in a window, or headless to PNG frames.
add_executable(shizuku-demo demo_main.cpp)
target_link_libraries(shizuku-demo PRIVATE shizuku_display shizuku_input shizuku_common
  shizuku_render shizuku_core)
