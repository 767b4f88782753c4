# Tests of the programs' outside (CONTRACT.md): options, exit statuses, the JSON report.
# Target programs run through CMAKE_CROSSCOMPILING_EMULATOR in cross builds.
set(_emu "${CMAKE_CROSSCOMPILING_EMULATOR}")
function(shizuku_program_test name)
  cmake_parse_arguments(T "" "PROGRAM;RC;STDOUT;STDERR;STDERR_LINES" "ARGS;JSON_KEYS;JSON_EQUALS" ${ARGN})
  # Lists travel to the script joined with '|' (a ';' would split the test's command line).
  string(REPLACE ";" "|" args "${T_ARGS}")
  string(REPLACE ";" "|" emu "${_emu}")
  set(defs -DPROGRAM=$<TARGET_FILE:${T_PROGRAM}> "-DARGS=${args}" "-DEMULATOR=${emu}")
  if(DEFINED T_RC)
    list(APPEND defs -DEXPECT_RC=${T_RC})
  endif()
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DSTDOUT_REGEX=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DSTDERR_REGEX=${T_STDERR}")
  endif()
  if(DEFINED T_STDERR_LINES)
    list(APPEND defs -DSTDERR_LINES=${T_STDERR_LINES})
  endif()
  if(T_JSON_KEYS)
    string(REPLACE ";" "|" keys "${T_JSON_KEYS}")
    list(APPEND defs "-DJSON_KEYS=${keys}")
  endif()
  if(T_JSON_EQUALS)
    string(REPLACE ";" "|" equals "${T_JSON_EQUALS}")
    list(APPEND defs "-DJSON_EQUALS=${equals}")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_program.cmake)
  set_tests_properties(${name} PROPERTIES LABELS programs TIMEOUT 600)
endfunction()

string(REPLACE ";" "|" emu_joined "${_emu}")
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_report_keys
  scene model real steps seconds step_hz
  volume_ul.emitted volume_ul.initial volume_ul.containers volume_ul.flows volume_ul.falling
  volume_ul.droplets volume_ul.ground volume_ul.error
  containers.beaker.volume_ul containers.beaker.level_cm containers.beaker.max_volume_ul
  containers.beaker.outflow_point containers.glass.volume_ul containers.tank.volume_ul
  peak.key_particles peak.segments peak.droplets
  degraded.particle_pool_full degraded.segment_pool_full degraded.droplet_pool_full
  memory_bytes.world state_hash step_us.median step_us.p99)

shizuku_program_test(sim_list PROGRAM shizuku-sim ARGS --list STDOUT "lab\n.*tap-cup\n")
foreach(real fixed float double)
  shizuku_program_test(sim_lab_json_${real} PROGRAM shizuku-sim ARGS lab --json --real ${real}
    JSON_KEYS ${_report_keys}
    JSON_EQUALS "volume_ul.error=0" "scene=lab" "real=${real}" "steps=720" "step_hz=60")
endforeach()
shizuku_program_test(sim_scene_file PROGRAM shizuku-sim
  ARGS ${_data}/good.scene --json --seconds 2
  JSON_EQUALS "scene=good" "steps=240" "step_hz=120" "volume_ul.error=0")
shizuku_program_test(sim_bad_scene_names_line PROGRAM shizuku-sim ARGS ${_data}/bad-value.scene
  RC 2 STDERR "bad-value.scene:6: .*radius" STDERR_LINES 1)
shizuku_program_test(sim_unknown_key_names_line PROGRAM shizuku-sim ARGS ${_data}/bad-key.scene
  RC 2 STDERR "bad-key.scene:4: .*colour" STDERR_LINES 1)
shizuku_program_test(sim_no_such_scene PROGRAM shizuku-sim ARGS no-such-scene RC 2
  STDERR "no-such-scene" STDERR_LINES 1)
shizuku_program_test(sim_unknown_option PROGRAM shizuku-sim ARGS lab --frobnicate RC 2
  STDERR "--frobnicate" STDERR_LINES 1)
shizuku_program_test(sim_bad_real PROGRAM shizuku-sim ARGS lab --real half RC 2
  STDERR "half" STDERR_LINES 1)
shizuku_program_test(sim_bad_seconds PROGRAM shizuku-sim ARGS lab --seconds -3 RC 2
  STDERR "seconds" STDERR_LINES 1)
shizuku_program_test(sim_hex_seconds PROGRAM shizuku-sim ARGS lab --seconds 0x10 RC 2
  STDERR "--seconds: '0x10' is not a number in 0..86400" STDERR_LINES 1)
shizuku_program_test(sim_print_unknown PROGRAM shizuku-sim ARGS --print no-such-scene RC 2
  STDERR "--print: 'no-such-scene' is not a built-in scene" STDERR_LINES 1)
shizuku_program_test(sim_print PROGRAM shizuku-sim ARGS --print tap-cup
  STDOUT "^# tap-cup: .*\\[scene\\]\nname     = tap-cup\n")
# Every built-in scene's --print text, run as a file, is the same scene as the built-in.
add_test(NAME sim_print_round_trip COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:shizuku-sim>
  "-DEMULATOR=${emu_joined}" -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/printed
  -P ${CMAKE_CURRENT_SOURCE_DIR}/print_round_trip.cmake)
set_tests_properties(sim_print_round_trip PROPERTIES LABELS programs TIMEOUT 600)
shizuku_program_test(sim_missing_value PROGRAM shizuku-sim ARGS lab --real RC 2
  STDERR "--real" STDERR_LINES 1)
shizuku_program_test(sim_no_scene PROGRAM shizuku-sim RC 2 STDERR "usage")
shizuku_program_test(sim_directory_as_scene PROGRAM shizuku-sim ARGS ${_data} RC 2
  STDERR_LINES 1)
shizuku_program_test(sim_trace PROGRAM shizuku-sim
  ARGS tap-cup --seconds 1 --trace ${CMAKE_CURRENT_BINARY_DIR}/tap-cup-trace.csv
  STDOUT "error 0 uL")
shizuku_program_test(sim_loop_hour PROGRAM shizuku-sim ARGS lab --loop --seconds 3600 --json
  JSON_EQUALS "volume_ul.error=0" "volume_ul.emitted=90000000" "steps=216000")
shizuku_program_test(bench_memory PROGRAM shizuku-bench ARGS memory
  STDOUT "tap-cup world \\(fixed\\): [0-9]+ bytes")
shizuku_program_test(bench_unknown_command PROGRAM shizuku-bench ARGS frobnicate RC 2
  STDERR "unknown command 'frobnicate'" STDERR_LINES 1)
shizuku_program_test(bench_unknown_option PROGRAM shizuku-bench ARGS knobs --frobnicate RC 2
  STDERR "shizuku-bench knobs: unknown option '--frobnicate'" STDERR_LINES 1)
shizuku_program_test(bench_csv_into_a_missing_directory PROGRAM shizuku-bench
  ARGS memory --csv ${CMAKE_CURRENT_BINARY_DIR}/no-such-directory/memory.csv RC 2
  STDERR "shizuku-bench memory: --csv: cannot write '.*/no-such-directory/memory.csv': no directory" STDERR_LINES 1)
# A file that cannot be written (a full device) is one line, and no "wrote" after it.
shizuku_program_test(bench_csv_not_written PROGRAM shizuku-bench ARGS memory --csv /dev/full
  RC 1 STDERR "cannot write '/dev/full'" STDERR_LINES 1 STDOUT "\\([0-9.]+ s\\)\n$")
shizuku_program_test(bench_bad_rounds PROGRAM shizuku-bench ARGS models --rounds 0 RC 2
  STDERR "--rounds: '0' is not a whole number in 1..99" STDERR_LINES 1)

# The hostile scenes (tests/data/hostile/: each a defect a hostile user found) run in every
# scalar type with the ledger exact and nothing left falling; in the ASan + fixed-trap build
# any wrapping Q16.16 operation on the way traps. Some also pin where the liquid ends.
file(GLOB _hostile ${_data}/hostile/*.scene)
foreach(scene ${_hostile})
  get_filename_component(stem ${scene} NAME_WE)
  set(_expect "volume_ul.error=0" "volume_ul.falling=0")
  if(stem STREQUAL "cup-under-tank")
    list(APPEND _expect "containers.cup.volume_ul=0" "containers.tank.volume_ul=3000000")
  elseif(stem STREQUAL "runaway")
    list(APPEND _expect "volume_ul.ground=30000" "containers.tank.volume_ul=0")
  elseif(stem STREQUAL "deep-scoop")
    list(APPEND _expect "containers.cup.volume_ul=169646")
  endif()
  foreach(real fixed float double)
    shizuku_program_test(sim_hostile_${stem}_${real} PROGRAM shizuku-sim
      ARGS ${scene} --json --real ${real} JSON_EQUALS ${_expect})
  endforeach()
endforeach()
shizuku_program_test(sim_ambiguous_option PROGRAM shizuku-sim ARGS --p lab RC 2
  STDERR "ambiguous option '--p' \\(--print, --particles-per-ml\\)" STDERR_LINES 1)
