# Tests of the programs' outside (CONTRACT.md): options, exit statuses, the JSON report.
# Target programs run through CMAKE_CROSSCOMPILING_EMULATOR in cross builds.
# The report's writers (platform/sim/report_json.cpp) are unit-tested too (test_common.cpp).
target_link_libraries(shizuku_tests PRIVATE shizuku_report)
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
# lab on loop for SHIZUKU_LONG_RUN_SECONDS (an hour natively; tests/CMakeLists.txt), 300 mL a
# loop; the longest program test, so ctest starts it first (COST).
math(EXPR _loop_ul "${SHIZUKU_LONG_RUN_LOOPS} * 300000")
math(EXPR _loop_steps "${SHIZUKU_LONG_RUN_SECONDS} * 60")  # lab steps at 60 Hz
shizuku_program_test(sim_loop_hour PROGRAM shizuku-sim
  ARGS lab --loop --seconds ${SHIZUKU_LONG_RUN_SECONDS} --json
  JSON_EQUALS "volume_ul.error=0" "volume_ul.emitted=${_loop_ul}" "steps=${_loop_steps}")
set_tests_properties(sim_loop_hour PROPERTIES COST 1000)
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
# shizuku-bench waves --quick: every wave knob in every scalar type and lab with and without
# waves (about 10 s natively; not under an emulator, where it would take minutes).
if(NOT CMAKE_CROSSCOMPILING)
  shizuku_program_test(bench_waves_quick PROGRAM shizuku-bench
    ARGS waves --quick --rounds 1 --csv ${CMAKE_CURRENT_BINARY_DIR}/waves.csv
    --svg ${CMAKE_CURRENT_BINARY_DIR}/waves.svg
    STDOUT "ledger error at the end 0 uL at most; every wave figure finite: yes.*lab world with waves \\(fixed\\): [0-9]+ bytes")
endif()
# shizuku-bench dyes --quick: the dye grids' knobs in every scalar type, every ledger exact
# and every concentration in range, and lab's cost and bytes with and without color.
if(NOT CMAKE_CROSSCOMPILING)
  shizuku_program_test(bench_dyes_quick PROGRAM shizuku-bench
    ARGS dyes --quick --rounds 1 --csv ${CMAKE_CURRENT_BINARY_DIR}/dyes.csv
    --svg ${CMAKE_CURRENT_BINARY_DIR}/dyes.svg
    STDOUT "volume and dye ledger errors 0 uL at most; every concentration in \\[0, 1\\] at every sample: yes.*lab world with color \\(fixed\\): [0-9]+ bytes")
endif()
# shizuku-bench metaballs --quick: marching cubes at every cell size beside the envelope and the
# quads, both scenes and models (cost printed, not bounded).
if(NOT CMAKE_CROSSCOMPILING)
  shizuku_program_test(bench_metaballs_quick PROGRAM shizuku-bench ARGS metaballs --quick
    STDOUT "metaballs \\(fixed\\).*\\| lab +\\| conventional N=40 \\| mc 1 mm .*\\| heavy-pour +\\| key +\\| mc 2 mm ")
endif()
# shizuku-bench chemistry --quick: one solve's cost printed in every type (not bounded: a time
# threshold would flake), every type's pH within 0.001 of double's, ph-lab's ledgers exact,
# lab without solutes, and ph-lab's two titrations within 0.05 pH of the analytic curve away
# from the steep part (the bench's own checks line).
if(NOT CMAKE_CROSSCOMPILING)
  shizuku_program_test(bench_chemistry_quick PROGRAM shizuku-bench
    ARGS chemistry --quick --rounds 1 --csv ${CMAKE_CURRENT_BINARY_DIR}/titration.csv
    --svg ${CMAKE_CURRENT_BINARY_DIR}/titration.svg
    STDOUT "\\| 4 species \\+ indicator: HF, NaF, NH4Cl, CH3COOH, BTB +\\| 50.0 +\\| 3\\.348[0-9] +\\| 3\\.348[0-9] +\\| 3\\.348[0-9] +\\| [0-9]+ +\\| [0-9]+ +\\| [0-9]+ .*one solve in Fixed, the dearest mixture: [0-9]+ ns.*checks: .*steep part: yes\n")
endif()

# ---- Surfaces (waves, vortex) and rods in the report and the trace (CONTRACT.md) ----------------
# A check script of this file's own, written at configure time: runs a program, then checks
# JSON numbers against bounds (ABOVE/BELOW "key>number"), keys that must be missing (ABSENT:
# a path, or a bare word that must not appear at all), and a --trace CSV: its exact header
# (TRACE_HEADER), a column's value on the last row (LAST "col>number", "col<number") and
# somewhere in the run (ANY "col>number", "col<number").
set(_surface_check ${CMAKE_CURRENT_BINARY_DIR}/surface_check.cmake)
file(WRITE ${_surface_check} [==[
foreach(v ARGS EMULATOR ABOVE BELOW ABSENT LAST ANY)
  string(REPLACE "|" ";" ${v} "${${v}}")
endforeach()
execute_process(COMMAND ${EMULATOR} ${PROGRAM} ${ARGS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "exit status ${rc}\nstdout:\n${out}\nstderr:\n${err}")
endif()
macro(compare pair)
  string(REGEX MATCH "^([^<>]*)([<>])(.*)$" _ "${pair}")
  set(_key "${CMAKE_MATCH_1}")
  set(_op "${CMAKE_MATCH_2}")
  set(_bound "${CMAKE_MATCH_3}")
endmacro()
foreach(pair IN LISTS ABOVE BELOW)
  compare("${pair}")
  string(REPLACE "." ";" parts "${_key}")
  string(JSON value ERROR_VARIABLE json_error GET "${out}" ${parts})
  if(json_error)
    message(FATAL_ERROR "JSON '${_key}' missing: ${json_error}\n${out}")
  endif()
  if((_op STREQUAL ">" AND NOT value GREATER _bound) OR (_op STREQUAL "<" AND NOT value LESS _bound))
    message(FATAL_ERROR "JSON '${_key}' is ${value}, expected ${_op} ${_bound}\n${out}")
  endif()
endforeach()
foreach(key IN LISTS ABSENT)
  if(key MATCHES "\\.")
    string(REPLACE "." ";" parts "${key}")
    string(JSON value ERROR_VARIABLE json_error GET "${out}" ${parts})
    if(NOT json_error)
      message(FATAL_ERROR "JSON '${key}' is there (${value}), expected none\n${out}")
    endif()
  else()
    string(FIND "${out}" "${key}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "'${key}' appears in the output, expected nowhere\n${out}")
    endif()
  endif()
endforeach()
if(DEFINED TRACE)
  file(STRINGS ${TRACE} rows)
  list(GET rows 0 header)
  if(DEFINED TRACE_HEADER AND NOT header STREQUAL TRACE_HEADER)
    message(FATAL_ERROR "trace header is\n${header}\nexpected\n${TRACE_HEADER}")
  endif()
  string(REPLACE "," ";" columns "${header}")
  list(LENGTH columns width)
  list(POP_FRONT rows)
  list(GET rows -1 last_row)
  macro(cell row name out_var)
    list(FIND columns "${name}" _col)
    if(_col EQUAL -1)
      message(FATAL_ERROR "trace has no column '${name}': ${header}")
    endif()
    string(REPLACE "," ";" _cells "${row}")
    list(LENGTH _cells _n)
    if(NOT _n EQUAL width)
      message(FATAL_ERROR "trace row has ${_n} cells, the header ${width}: ${row}")
    endif()
    list(GET _cells ${_col} ${out_var})
  endmacro()
  foreach(pair IN LISTS LAST)
    compare("${pair}")
    cell("${last_row}" "${_key}" value)
    if((_op STREQUAL ">" AND NOT value GREATER _bound) OR (_op STREQUAL "<" AND NOT value LESS _bound))
      message(FATAL_ERROR "trace '${_key}' ends at ${value}, expected ${_op} ${_bound}")
    endif()
  endforeach()
  foreach(pair IN LISTS ANY)
    compare("${pair}")
    set(found FALSE)
    foreach(row IN LISTS rows)
      cell("${row}" "${_key}" value)
      if((_op STREQUAL ">" AND value GREATER _bound) OR (_op STREQUAL "<" AND value LESS _bound))
        set(found TRUE)
        break()
      endif()
    endforeach()
    if(NOT found)
      message(FATAL_ERROR "trace '${_key}' is never ${_op} ${_bound}")
    endif()
  endforeach()
endif()
]==])
function(shizuku_surface_test name)
  cmake_parse_arguments(T "" "PROGRAM;TRACE;TRACE_HEADER" "ARGS;ABOVE;BELOW;ABSENT;LAST;ANY" ${ARGN})
  set(defs -DPROGRAM=$<TARGET_FILE:${T_PROGRAM}> "-DEMULATOR=${emu_joined}")
  foreach(v ARGS ABOVE BELOW ABSENT LAST ANY)
    string(REPLACE ";" "|" joined "${T_${v}}")
    list(APPEND defs "-D${v}=${joined}")
  endforeach()
  if(T_TRACE)
    list(APPEND defs "-DTRACE=${T_TRACE}" "-DTRACE_HEADER=${T_TRACE_HEADER}")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${_surface_check})
  set_tests_properties(${name} PROPERTIES LABELS programs TIMEOUT 600)
endfunction()

set(_surface_keys wave_rms_mm wave_max_mm vortex_omega_rad_s vortex_core_cm vortex_dip_mm)
list(TRANSFORM _surface_keys PREPEND containers.glass.surface. OUTPUT_VARIABLE _glass_surface)
set(_old_columns "falling_ul,droplets_ul,flows_ul,ground_ul,emitted_ul,error_ul,key_particles,segments")
# stir: the rod spins the glass up (a vortex slower than the rod's 12.6 rad/s, a dip at the
# centre); the rod is reported; the whole run in each scalar type.
foreach(real fixed float double)
  shizuku_program_test(sim_stir_json_${real} PROGRAM shizuku-sim ARGS stir --json --real ${real}
    JSON_KEYS ${_glass_surface} rods.stirrer.position
    JSON_EQUALS "volume_ul.error=0" "scene=stir")
endforeach()
shizuku_surface_test(sim_stir_surface PROGRAM shizuku-sim ARGS stir --json --seconds 5
  ABOVE "containers.glass.surface.vortex_omega_rad_s>1" "containers.glass.surface.vortex_core_cm>0"
        "containers.glass.surface.vortex_dip_mm>0" "containers.glass.surface.wave_max_mm>0"
        "rods.stirrer.position.1>8.79"
  BELOW "containers.glass.surface.vortex_omega_rad_s<12.6" "rods.stirrer.position.1<8.81")
shizuku_surface_test(sim_stir_trace PROGRAM shizuku-sim
  ARGS stir --seconds 4 --trace ${CMAKE_CURRENT_BINARY_DIR}/stir-trace.csv
  TRACE ${CMAKE_CURRENT_BINARY_DIR}/stir-trace.csv
  TRACE_HEADER "step,time_s,glass_ul,${_old_columns},glass.wave_x_mm,glass.wave_rms_mm,glass.vortex_omega_rad_s,glass.vortex_core_cm,glass.vortex_dip_mm"
  LAST "glass.vortex_omega_rad_s>1" "glass.vortex_dip_mm>0" "glass.vortex_core_cm>0" "error_ul<1")
# slosh: waves only (no vortex fields in the trace, zeros in the report), no rods.
shizuku_program_test(sim_slosh_json PROGRAM shizuku-sim ARGS slosh --json
  JSON_KEYS ${_glass_surface}
  JSON_EQUALS "volume_ul.error=0" "scene=slosh")
shizuku_surface_test(sim_slosh_surface PROGRAM shizuku-sim ARGS slosh --json --seconds 2
  ABOVE "containers.glass.surface.wave_rms_mm>0" "containers.glass.surface.wave_max_mm>0.5"
        "containers.glass.surface.vortex_omega_rad_s>-0.000001"
        "containers.glass.surface.vortex_dip_mm>-0.000001"
  BELOW "containers.glass.surface.vortex_omega_rad_s<0.000001"
        "containers.glass.surface.vortex_dip_mm<0.000001"
  ABSENT rods)
shizuku_surface_test(sim_slosh_trace PROGRAM shizuku-sim
  ARGS slosh --seconds 2 --trace ${CMAKE_CURRENT_BINARY_DIR}/slosh-trace.csv
  TRACE ${CMAKE_CURRENT_BINARY_DIR}/slosh-trace.csv
  TRACE_HEADER "step,time_s,glass_ul,${_old_columns},glass.wave_x_mm,glass.wave_rms_mm"
  ANY "glass.wave_x_mm>0.1" "glass.wave_x_mm<-0.1" "glass.wave_rms_mm>0.1")
# dye-mix at 1.2 s: the blue (dye 0: sources come first) is on the -x side of the mixing
# glass's axis where the stream lands, the yellow (dye 1) spread over the glass; tap-cup has
# no dyes and no dye_spread.
shizuku_surface_test(sim_dye_mix_spread PROGRAM shizuku-sim ARGS dye-mix --json --seconds 1.2
  ABOVE "containers.mix.dye_spread.0.variance_cm2>0.5" "containers.mix.dye_spread.1.variance_cm2>2"
        "dyes.0.error>-1"
  BELOW "containers.mix.dye_spread.0.x_cm<-0.4" "dyes.0.error<1" "dyes.1.error<1")
# ---- Chemistry in the report and the trace (CONTRACT.md: containers.NAME.ph, solutes) ----------
# ph-lab's colours are its indicators' alone (clear water, no dyes). Early (1.5 s): the acid
# beaker yellow (BTB at pH 1), the base beaker blue (pH 13), the titrand colourless
# (phenolphthalein at pH 3). At the end (32 s): the acid beaker has taken all the base, pH 12,
# blue (b well above r); the titrand is past its equivalence point (26 s), pH 12, pink (r and b
# well above g). Every species' ledger is exact; there is no `dyes` array.
set(_ph_lab_exact "")
set(_ph_lab_exact_below "")
foreach(j 0 1 2 3 4)  # HCl BTB NaOH CH3COOH phenolphthalein
  list(APPEND _ph_lab_exact "solutes.${j}.error>-1")
  list(APPEND _ph_lab_exact_below "solutes.${j}.error<1")
endforeach()
shizuku_surface_test(sim_ph_lab_early PROGRAM shizuku-sim ARGS ph-lab --json --seconds 1.5
  ABOVE "containers.acid.color.0>0.9" "containers.acid.color.1>0.85" "containers.acid.ph>0.99"
        "containers.base.color.2>0.9" "containers.base.ph>12.9"
        "containers.titrand.color.0>0.99" "containers.titrand.color.1>0.99"
        "containers.titrand.color.2>0.99" ${_ph_lab_exact}
  BELOW "containers.acid.color.2<0.7" "containers.acid.ph<1.01" "containers.base.color.0<0.7"
        "containers.titrand.ph<4" ${_ph_lab_exact_below}
  ABSENT dyes dye_spread)
foreach(real fixed float double)
  shizuku_surface_test(sim_ph_lab_end_${real} PROGRAM shizuku-sim ARGS ph-lab --json --real ${real}
    ABOVE "containers.acid.ph>11" "containers.titrand.ph>11" "containers.acid.color.2>0.9"
          "containers.titrand.color.0>0.95" "containers.titrand.color.2>0.88"
          "solutes.0.initial>0" ${_ph_lab_exact}
    BELOW "containers.acid.color.0<0.7" "containers.titrand.color.1<0.83" "volume_ul.error<1"
          ${_ph_lab_exact_below}
    ABSENT dyes)
endforeach()
shizuku_program_test(sim_ph_lab_json_keys PROGRAM shizuku-sim ARGS ph-lab --json --seconds 1
  JSON_KEYS containers.acid.ph containers.acid.color containers.titrand.ph solutes.0.species
            solutes.0.initial solutes.0.emitted solutes.0.containers solutes.0.falling
            solutes.0.droplets solutes.0.ground solutes.0.error
  JSON_EQUALS "solutes.0.species=HCl" "solutes.1.species=BTB" "solutes.2.species=NaOH"
              "solutes.3.species=CH3COOH" "solutes.4.species=phenolphthalein"
              "solutes.0.error=0" "solutes.4.error=0" "volume_ul.error=0")
# The text report: each container's pH and each species' ledger.
shizuku_program_test(sim_ph_lab_text PROGRAM shizuku-sim ARGS ph-lab --seconds 1.5
  STDOUT "acid +pH 1\\.000\n +base +pH 13\\.000\n +titrand +pH 3\\.[0-9]+\n.*solute HCl +initial 5000000000, .*error 0 pmol\n.*solute phenolphthalein +initial 1250000, .*error 0 pmol\n")
# The trace: a NAME.ph column per container after the volumes; the acid beaker goes from pH 1
# to 12 while the base is poured into it (4.8 to 5.2 s).
shizuku_surface_test(sim_ph_lab_trace PROGRAM shizuku-sim
  ARGS ph-lab --seconds 6 --trace ${CMAKE_CURRENT_BINARY_DIR}/ph-lab-trace.csv
  TRACE ${CMAKE_CURRENT_BINARY_DIR}/ph-lab-trace.csv
  TRACE_HEADER "step,time_s,acid_ul,base_ul,titrand_ul,${_old_columns},acid.ph,base.ph,titrand.ph"
  ANY "acid.ph<1.01" "titrand.ph<3"
  LAST "acid.ph>11" "titrand.ph>4" "titrand.ph<5" "error_ul<1")
# A custom [species] indicator (red in acid, blue in base) in a yellow dye's water: the
# colour is both (Beer-Lambert: red times yellow at the start, blue times yellow at the end),
# with a ledger for the dye and for each species.
set(_indicator_dye ${_data}/indicator-dye.scene)
shizuku_surface_test(sim_indicator_with_dye_start PROGRAM shizuku-sim
  ARGS ${_indicator_dye} --json --seconds 0.2
  ABOVE "containers.glass.color.0>0.9" "containers.glass.ph>1.99" "dyes.0.initial>0"
        "solutes.0.error>-1" "solutes.1.error>-1" "solutes.2.error>-1"
  BELOW "containers.glass.color.1<0.35" "containers.glass.color.2<0.2" "containers.glass.ph<2.01"
        "dyes.0.error<1" "solutes.0.error<1" "solutes.1.error<1" "solutes.2.error<1")
shizuku_surface_test(sim_indicator_with_dye_end PROGRAM shizuku-sim ARGS ${_indicator_dye} --json
  ABOVE "containers.glass.ph>11" "containers.glass.color.2>0.5" "dyes.0.error>-1"
        "solutes.0.error>-1" "solutes.2.emitted>0"
  BELOW "containers.glass.color.0<0.4" "containers.glass.color.1<0.4" "dyes.0.error<1"
        "solutes.0.error<1" "solutes.1.error<1" "solutes.2.error<1")
shizuku_program_test(sim_indicator_with_dye_keys PROGRAM shizuku-sim ARGS ${_indicator_dye} --json
  JSON_KEYS containers.glass.color containers.glass.ph containers.glass.dye_spread dyes.0.error
            solutes.0.error
  JSON_EQUALS "solutes.0.species=redblue" "solutes.1.species=HCl" "solutes.2.species=NaOH"
              "volume_ul.error=0")
# shizuku-demo prints each container's pH at the end of a chemistry scene.
if(SHIZUKU_WITH_GLES)
  shizuku_program_test(demo_ph_lab_prints_ph PROGRAM shizuku-demo
    ARGS ph-lab --bench --seconds 1.5 --size 64x48
    STDOUT "container acid: 50.0 mL at 0.00 5.20 0.00, pH 1.000\ncontainer base: 60.0 mL at -14.00 5.20 0.00, pH 13.000\n.*volume error 0 uL")
endif()
# Without chemistry no pH and no solutes: dye-mix's and tap-cup's reports have neither.
shizuku_surface_test(sim_dye_mix_no_ph PROGRAM shizuku-sim ARGS dye-mix --json --seconds 0.5
  ABSENT containers.mix.ph solutes)

# tap-cup: no waves, no vortex, no rods: the report and the trace as before.
shizuku_surface_test(sim_tap_cup_no_surface PROGRAM shizuku-sim ARGS tap-cup --json
  ABSENT containers.cup.surface rods surface wave_ vortex_ dye_spread dyes solutes
         containers.cup.ph)
shizuku_surface_test(sim_tap_cup_trace_as_before PROGRAM shizuku-sim
  ARGS tap-cup --seconds 1 --trace ${CMAKE_CURRENT_BINARY_DIR}/tap-cup-trace-old.csv
  TRACE ${CMAKE_CURRENT_BINARY_DIR}/tap-cup-trace-old.csv
  TRACE_HEADER "step,time_s,cup_ul,${_old_columns}")

# The demo moves a rod from an input log (`rod I ...` lines) and refuses a rod that is not
# there, noting it once; written here, at configure time.
if(SHIZUKU_WITH_GLES)
  set(_rod_logs ${CMAKE_CURRENT_BINARY_DIR}/logs)
  file(WRITE ${_rod_logs}/stir-rod.log "# shizuku input log 1\n# scene stir real fixed step_hz 60\n10 rod 0 1.000000 9.000000 -0.500000 0.000000 0.000000 0.000000\n30 rod 0 -1.500000 9.500000 0.500000 0.000000 0.000000 0.000000\n60 end\n")
  file(WRITE ${_rod_logs}/stir-no-rod.log "# shizuku input log 1\n# scene stir real fixed step_hz 60\n10 rod 5 1.000000 9.000000 -0.500000 0.000000 0.000000 0.000000\n11 rod 5 1.000000 9.000000 -0.500000 0.000000 0.000000 0.000000\n20 end\n")
  shizuku_program_test(demo_replays_rod_commands PROGRAM shizuku-demo
    ARGS stir --input ${_rod_logs}/stir-rod.log --bench --size 64x48
    STDOUT "60 steps.*rod stirrer at -1.50 9.50 0.50.*volume error 0 uL")
  shizuku_program_test(demo_rod_commands_for_no_such_rod PROGRAM shizuku-demo
    ARGS stir --input ${_rod_logs}/stir-no-rod.log --bench --size 64x48
    STDOUT "rod stirrer at .*input: 2 pose \\(2 rod\\) and 0 tap commands skipped"
    STDERR "rod 5 cannot be moved by input \\(no such rod" STDERR_LINES 1)
endif()
# ---- Concave containers in the report (CONTRACT.md: containers.NAME.parts, flows) ---------------
# flask-pour at 3.5 s: the Erlenmeyer tipped over the beaker, its cone holding most of its liquid
# (part 0), its neck (part 1) passing it on: liquid on its way counts in `flows`, the beaker is
# filling, nothing is lost. At 11 s, laid on its side: the cone keeps what lies below the neck's
# sill (about 60 mL of the Erlenmeyer's 286 at 90 degrees), the neck holds none.
shizuku_program_test(sim_flask_pour_json_keys PROGRAM shizuku-sim ARGS flask-pour --json --seconds 1
  JSON_KEYS containers.flask.parts.0.volume_ul containers.flask.parts.0.level_cm
            containers.flask.parts.1.volume_ul containers.flask.parts.1.level_cm volume_ul.flows)
shizuku_surface_test(sim_flask_pour_pouring PROGRAM shizuku-sim ARGS flask-pour --json --seconds 3.5
  ABOVE "containers.flask.parts.0.volume_ul>60000" "volume_ul.flows>0"
        "containers.beaker.volume_ul>1000" "volume_ul.error>-1"
  BELOW "containers.flask.parts.1.volume_ul<20000" "volume_ul.error<1")
shizuku_surface_test(sim_flask_pour_on_its_side PROGRAM shizuku-sim ARGS flask-pour --json --seconds 11
  ABOVE "containers.flask.parts.0.volume_ul>55000" "containers.beaker.volume_ul>60000"
        "volume_ul.error>-1"
  BELOW "containers.flask.parts.0.volume_ul<80000" "containers.flask.parts.1.volume_ul<1"
        "volume_ul.error<1")
shizuku_surface_test(sim_tap_cup_has_no_parts PROGRAM shizuku-sim ARGS tap-cup --json --seconds 1
  ABOVE "volume_ul.error>-1" BELOW "volume_ul.error<1" ABSENT containers.cup.parts)
