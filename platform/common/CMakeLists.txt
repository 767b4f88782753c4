# shizuku_common: code the programs share, without GL; built in every configuration (cross
# builds too).
add_library(shizuku_common STATIC cli.cpp scene_load.cpp png_write.cpp stats.cpp stb_impl.cpp)
target_include_directories(shizuku_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shizuku_common PUBLIC shizuku_core)

# stb (libstb-dev) for PNG: headers only, the same for every architecture, so cross builds
# take them from the host's /usr/include/stb too (cross compilers do not search /usr/include).
find_path(SHIZUKU_STB_INCLUDE stb_image_write.h PATHS /usr/include/stb PATH_SUFFIXES stb
  NO_CMAKE_FIND_ROOT_PATH)
if(NOT SHIZUKU_STB_INCLUDE OR NOT EXISTS ${SHIZUKU_STB_INCLUDE}/stb_image.h)
  message(FATAL_ERROR "stb headers not found (apt-get install libstb-dev, or .ci/install-deps)")
endif()
target_include_directories(shizuku_common SYSTEM PRIVATE ${SHIZUKU_STB_INCLUDE})
set_source_files_properties(stb_impl.cpp PROPERTIES COMPILE_OPTIONS -w)
