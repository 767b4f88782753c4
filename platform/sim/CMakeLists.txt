# shizuku-sim: runs a scene headless and prints the report. Core and common only (no GL, no
# display backend).
add_executable(shizuku-sim sim_main.cpp sim_options.cpp report_json.cpp)
target_link_libraries(shizuku-sim PRIVATE shizuku_common shizuku_core)
