# fluidize_add_test(NAME SOURCES src... [LIBS lib...])
#
# Builds one GoogleTest binary per enabled Kokkos backend with TEST_EXECSPACE set to it, and
# registers the runs with CTest: Serial once, OpenMP with 1 and with 2 threads. CUDA binaries
# are built (so device code is compiled) and run only with FLUIDIZE_RUN_DEVICE_TESTS=ON.
option(FLUIDIZE_RUN_DEVICE_TESTS "Register the CUDA test binaries with CTest (needs a GPU)" OFF)

# Every GoogleTest binary, so a build can stop at them (scripts/test-kokkos4.sh, the clang stage).
add_custom_target(fluidize_unit_tests)

# One GoogleTest main for all of them: it does not depend on the backend, and compiling it
# into each binary was 100 compiles per CI run (about 4 minutes on 2 cores, 9 s each in nvcc).
add_library(fluidize_test_main OBJECT "${PROJECT_SOURCE_DIR}/tests/test_main.cpp")
target_link_libraries(fluidize_test_main PUBLIC Kokkos::kokkos GTest::gtest)
fluidize_project_target(fluidize_test_main)

set(_fluidize_space_SERIAL Kokkos::Serial)
set(_fluidize_space_OPENMP Kokkos::OpenMP)
set(_fluidize_space_CUDA Kokkos::Cuda)

function(fluidize_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  foreach(backend ${FLUIDIZE_TEST_BACKENDS})
    string(TOLOWER ${backend} suffix)
    set(target ${name}_${suffix})
    add_executable(${target} ${ARG_SOURCES})
    target_compile_definitions(${target} PRIVATE TEST_EXECSPACE=${_fluidize_space_${backend}})
    target_link_libraries(${target} PRIVATE fluidize_test_main ${ARG_LIBS} GTest::gtest)
    fluidize_project_target(${target})
    add_dependencies(fluidize_unit_tests ${target})
    set(env "FLUIDIZE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    if(backend STREQUAL "SERIAL")
      add_test(NAME ${target} COMMAND ${target})
      # Kokkos initialises OpenMP in this binary too (the host space of a build with both):
      # without one passive thread its idle pool spins against the other ctest jobs, which made
      # a 2 s test take 900 s on a loaded 2-core CI machine.
      set_tests_properties(${target} PROPERTIES LABELS serial PROCESSORS 1
        ENVIRONMENT "${env};OMP_NUM_THREADS=1;OMP_PROC_BIND=false;OMP_WAIT_POLICY=PASSIVE")
    elseif(backend STREQUAL "OPENMP")
      foreach(threads 1 2)
        add_test(NAME ${target}_${threads}t COMMAND ${target} --kokkos-threads=${threads})
        # PROCESSORS keeps ctest -j from oversubscribing the cores: OpenMP barriers on a
        # descheduled thread made small-kernel tests hundreds of times slower. With the cores
        # its own, a team of two keeps the runtime's default wait (spin a while, then sleep):
        # PASSIVE put every barrier to sleep and back, five times the time (test_cfd_dem 50 s
        # against 9 s on 2 cores).
        set(wait "")
        if(threads EQUAL 1)
          set(wait ";OMP_WAIT_POLICY=PASSIVE")
        endif()
        set_tests_properties(${target}_${threads}t PROPERTIES LABELS openmp PROCESSORS ${threads}
          ENVIRONMENT "${env};OMP_NUM_THREADS=${threads};OMP_PROC_BIND=false${wait}")
      endforeach()
    elseif(backend STREQUAL "CUDA" AND FLUIDIZE_RUN_DEVICE_TESTS)
      add_test(NAME ${target} COMMAND ${target})
      set_tests_properties(${target} PROPERTIES LABELS cuda ENVIRONMENT "${env}")
    endif()
  endforeach()
endfunction()
