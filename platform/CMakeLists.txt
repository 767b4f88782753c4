# Programs' main functions and the platform backends.
# shizuku-sim links the core only (no GL, no platform backend).
add_executable(shizuku-sim sim_main.cpp report_json.cpp)
target_link_libraries(shizuku-sim PRIVATE shizuku_core)
