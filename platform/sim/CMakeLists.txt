# shizuku-sim: runs a scene headless and prints the report. Core and common only (no GL, no
# display backend). The report's writers are a library of their own (shizuku_report), so
# that the tests check them too (tests/programs.cmake links it into shizuku_tests).
add_library(shizuku_report STATIC report_json.cpp)
target_include_directories(shizuku_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shizuku_report PUBLIC shizuku_core)
add_executable(shizuku-sim sim_main.cpp sim_options.cpp)
target_link_libraries(shizuku-sim PRIVATE shizuku_report shizuku_common shizuku_core)
