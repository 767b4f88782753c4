# `shizuku-sim --print NAME` for every built-in scene (`--list`): the text, written to a file
# as printed, is the same scene as the built-in one: both runs give the same report (state
# hash, steps, volumes, memory). Used by tests/programs.cmake.
#   -DPROGRAM=path [-DEMULATOR="qemu|-L|..."] -DOUT_DIR=dir
string(REPLACE "|" ";" EMULATOR "${EMULATOR}")
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${EMULATOR} ${PROGRAM} --list RESULT_VARIABLE rc OUTPUT_VARIABLE names)
if(NOT rc EQUAL 0 OR names STREQUAL "")
  message(FATAL_ERROR "--list: exit status ${rc}")
endif()
string(REGEX REPLACE "\n$" "" names "${names}")
string(REPLACE "\n" ";" names "${names}")
set(keys scene model steps step_hz state_hash memory_bytes.world volume_ul.initial
  volume_ul.emitted volume_ul.containers volume_ul.falling volume_ul.ground volume_ul.error)
foreach(name IN LISTS names)
  set(file ${OUT_DIR}/${name}.scene)
  execute_process(COMMAND ${EMULATOR} ${PROGRAM} --print ${name} RESULT_VARIABLE rc
    OUTPUT_FILE ${file} ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
    message(FATAL_ERROR "--print ${name}: exit status ${rc}: ${err}")
  endif()
  foreach(what ${name} ${file})
    execute_process(COMMAND ${EMULATOR} ${PROGRAM} ${what} --json RESULT_VARIABLE rc
      OUTPUT_VARIABLE json ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "shizuku-sim ${what}: exit status ${rc}: ${err}")
    endif()
    set(report "")
    foreach(key IN LISTS keys)
      string(REPLACE "." ";" parts "${key}")
      string(JSON value GET "${json}" ${parts})
      string(APPEND report "${key}=${value} ")
    endforeach()
    if(what STREQUAL name)
      set(builtin "${report}")
    elseif(NOT report STREQUAL builtin)
      message(FATAL_ERROR "${name}: the printed scene runs differently:\n"
                          "built-in: ${builtin}\nprinted:  ${report}")
    endif()
  endforeach()
  message(STATUS "${name}: ${report}")
endforeach()
