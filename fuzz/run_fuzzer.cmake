# One bounded fuzz run for ctest: replays every input of REGRESSIONS (each once), then fuzzes RUNS
# executions from a fresh copy of the SEEDS directories (the committed seeds are never modified). Fails
# on any crash, hang (-timeout), leak or sanitizer report; prints libFuzzer's closing line.
#   cmake -DFUZZER=... -DSEEDS=a;b -DREGRESSIONS=dir -DRUNS=N -DMAX_LEN=N [-DDICT=file] -DWORK_DIR=dir
#         -DSUPPRESSIONS=f -P ...
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/corpus" "${WORK_DIR}/artifacts")
foreach(dir IN LISTS SEEDS)
    file(GLOB files "${dir}/*")
    foreach(f IN LISTS files)
        if(NOT IS_DIRECTORY "${f}")
            file(COPY "${f}" DESTINATION "${WORK_DIR}/corpus")
        endif()
    endforeach()
endforeach()
# LeakSanitizer: the suppressions name modules we do not own (tests/lsan.supp says why).
set(ENV{LSAN_OPTIONS} "suppressions=${SUPPRESSIONS}:print_suppressions=0")
set(ENV{UBSAN_OPTIONS} "halt_on_error=1:print_stacktrace=1")

file(GLOB regressions "${REGRESSIONS}/*")
if(regressions)
    execute_process(COMMAND "${FUZZER}" ${regressions} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "a regression input fails again (exit ${code}):\n${out}")
    endif()
    list(LENGTH regressions count)
    message(STATUS "replayed ${count} regression input(s)")
endif()

set(dict_option)
if(DICT)
    set(dict_option -dict=${DICT})
endif()
execute_process(
    COMMAND "${FUZZER}" ${dict_option} -runs=${RUNS} -max_len=${MAX_LEN} -timeout=30 -rss_limit_mb=2048 -print_final_stats=1
            -artifact_prefix=${WORK_DIR}/artifacts/ "${WORK_DIR}/corpus"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCH "Done [0-9]+ runs in [0-9]+ second\\(s\\)" done "${out}")
string(REGEX MATCH "stat::number_of_executed_units: [0-9]+" executed "${out}")
message(STATUS "${done} (${executed})")
if(NOT code EQUAL 0)
    file(GLOB artifacts "${WORK_DIR}/artifacts/*")
    message(FATAL_ERROR "fuzzer failed (exit ${code}), inputs kept: ${artifacts}\n${out}")
endif()
