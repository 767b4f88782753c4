# core_transfers_only: no file of the core but transfer.cpp adds to or takes from a volume
# counter (a place's volume_ul, or the ledger's falling / droplets / ground / emitted totals).
# Every change of liquid goes through WorldPhases::Transfer (core/src/transfer.cpp), so the
# ledger balances by construction (MODEL.md §11). The same holds for the amounts of dyes and
# solutes each place holds (a row's entry, the ground's, what the sources emitted): only
# Transfer adds to or takes from them. Run as: cmake -DSRC=<core/src> -P this.
cmake_minimum_required(VERSION 3.25)
file(GLOB sources ${SRC}/*.cpp ${SRC}/*.h)
set(pattern "(volume_ul|falling_ul_|droplets_ul_|ground_ul_|emitted_ul_)[ \t]*[-+]=|(\\+\\+|--)[ \t]*[a-z_.>-]*(volume_ul|_ul_)[^a-z_]|(amounts|container|particle|droplet|grain|ground|emitted|narrow|wide)\\[[^]]*\\][ \t]*[-+]=")
set(found "")
set(checked 0)
foreach(f ${sources})
  get_filename_component(name ${f} NAME)
  if(name STREQUAL "transfer.cpp")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS ${f} lines REGEX "${pattern}")
  foreach(l ${lines})
    string(STRIP "${l}" l)
    list(APPEND found "${name}: ${l}")
  endforeach()
endforeach()
if(checked LESS 10)
  message(FATAL_ERROR "core_transfers_only: only ${checked} files under ${SRC}: wrong path?")
endif()
if(found)
  list(JOIN found "\n  " text)
  message(FATAL_ERROR "volumes or dye/solute amounts changed outside Transfer (core/src/transfer.cpp):\n  ${text}")
endif()
message(STATUS "core_transfers_only: ${checked} files, every volume change goes through Transfer")
