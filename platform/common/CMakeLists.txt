# shizuku_common: code the programs share, without GL; built in every configuration (cross
# builds too).
add_library(shizuku_common STATIC cli.cpp scene_load.cpp png_write.cpp stats.cpp)
target_include_directories(shizuku_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shizuku_common PUBLIC shizuku_core)
