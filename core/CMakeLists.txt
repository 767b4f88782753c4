# The core: the liquid model, written once over its scalar type and explicitly instantiated
# for Fixed (Q16.16), float and double. No heap, no exceptions, no RTTI, no OS, GL or file
# headers, no libc or libm calls (tests/core_symbols.cmake checks the object code).
file(GLOB SHIZUKU_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(shizuku_core STATIC ${SHIZUKU_CORE_SOURCES})
target_include_directories(shizuku_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(shizuku_core PRIVATE -fno-exceptions -fno-rtti -fno-threadsafe-statics)
if(SHIZUKU_FIXED_TRAP)
  target_compile_definitions(shizuku_core PUBLIC SHIZUKU_FIXED_TRAP=1)
endif()
