# Runs `fluidize run` in two ways that must end bitwise identical, then compares checkpoints.
#   MODE=threads: the same case with OMP_NUM_THREADS=1 and 2.
#   MODE=restart: straight to STEPS, versus STEPS/2, restart, STEPS.
# cmake -DFLUIDIZE=exe -DCOMPARE=exe -DCASE=file -DWORK=dir -DSTEPS=n -DMODE=m [-DEXPECT_STATUS=s]
#       -P run_and_compare.cmake   (EXPECT_STATUS: the status summary.json must end with)
file(REMOVE_RECURSE "${WORK}")
function(run_fluidize threads out)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env OMP_NUM_THREADS=${threads} OMP_PROC_BIND=false
                          "${FLUIDIZE}" run "${CASE}" -o "${out}" -q ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fluidize run ${ARGN} failed (${rc}):\n${o}\n${e}")
  endif()
endfunction()

if(MODE STREQUAL "threads")
  run_fluidize(1 "${WORK}/a" --max-steps ${STEPS})
  run_fluidize(2 "${WORK}/b" --max-steps ${STEPS})
elseif(MODE STREQUAL "restart")
  math(EXPR half "${STEPS} / 2")
  run_fluidize(2 "${WORK}/a" --max-steps ${STEPS})
  run_fluidize(2 "${WORK}/b" --max-steps ${half})
  run_fluidize(2 "${WORK}/b" --restart "${WORK}/b/checkpoint.h5" --max-steps ${STEPS})
else()
  message(FATAL_ERROR "MODE must be threads or restart")
endif()

execute_process(COMMAND "${COMPARE}" "${WORK}/a/checkpoint.h5" "${WORK}/b/checkpoint.h5"
                RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "final states differ (${MODE}):\n${o}${e}")
endif()
file(READ "${WORK}/a/timeseries.csv" ta)
file(READ "${WORK}/b/timeseries.csv" tb)
if(NOT ta STREQUAL tb)
  message(FATAL_ERROR "timeseries.csv differs (${MODE})")
endif()
if(DEFINED EXPECT_STATUS)
  file(READ "${WORK}/a/summary.json" summary)
  if(NOT summary MATCHES "\"status\": \"${EXPECT_STATUS}\"")
    message(FATAL_ERROR "the run did not end with status ${EXPECT_STATUS}")
  endif()
endif()
message(STATUS "identical (${MODE})")
