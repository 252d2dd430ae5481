find_package(GTest REQUIRED)
include(FluidizeTesting)

fluidize_add_test(test_contact_geometry SOURCES test_contact_geometry.cpp LIBS fluidize_kernels Eigen3::Eigen)
fluidize_add_test(test_surface_gap SOURCES test_surface_gap.cpp LIBS fluidize_kernels Eigen3::Eigen)
fluidize_add_test(test_van_der_waals SOURCES test_van_der_waals.cpp LIBS fluidize_kernels Eigen3::Eigen)
fluidize_add_test(test_wall_contact SOURCES test_wall_contact.cpp LIBS fluidize_kernels Eigen3::Eigen)
fluidize_add_test(test_hertz_mindlin SOURCES test_hertz_mindlin.cpp LIBS fluidize_kernels)
fluidize_add_test(test_rigid_rotation SOURCES test_rigid_rotation.cpp LIBS fluidize_kernels)
fluidize_add_test(test_case_file SOURCES test_case_file.cpp LIBS fluidize_io)
fluidize_add_test(test_neighbor_list SOURCES test_neighbor_list.cpp LIBS fluidize_kernels Eigen3::Eigen)
fluidize_add_test(test_io SOURCES test_io.cpp LIBS fluidize_io Eigen3::Eigen)
fluidize_add_test(test_dem_physics SOURCES test_dem_physics.cpp LIBS fluidize_dem Eigen3::Eigen)
fluidize_add_test(test_dem_guards SOURCES test_dem_guards.cpp LIBS fluidize_dem)
fluidize_add_test(test_dem_cohesion SOURCES test_dem_cohesion.cpp LIBS fluidize_dem)
fluidize_add_test(test_bed_structure SOURCES test_bed_structure.cpp LIBS fluidize_dem)
fluidize_add_test(test_vdw_figures SOURCES test_vdw_figures.cpp ${PROJECT_SOURCE_DIR}/apps/vdw_figures.cpp LIBS fluidize_kernels)
fluidize_add_test(test_packing_setup SOURCES test_packing_setup.cpp LIBS fluidize_dem)
fluidize_add_test(test_periodic_tiling SOURCES test_periodic_tiling.cpp LIBS fluidize_dem)
fluidize_add_test(test_device_residency SOURCES test_device_residency.cpp LIBS fluidize_coupling)
fluidize_add_test(test_drag_laws SOURCES test_drag_laws.cpp LIBS fluidize_fluid)
fluidize_add_test(test_gas_column SOURCES test_gas_column.cpp LIBS fluidize_fluid)
fluidize_add_test(test_k_epsilon SOURCES test_k_epsilon.cpp LIBS fluidize_fluid)
fluidize_add_test(test_gas_sweep SOURCES test_gas_sweep.cpp LIBS fluidize_core)
fluidize_add_test(test_host_arrays SOURCES test_host_arrays.cpp LIBS fluidize_core)
fluidize_add_test(test_gas_coupling SOURCES test_gas_coupling.cpp LIBS fluidize_fluid)
fluidize_add_test(test_cfd_dem SOURCES test_cfd_dem.cpp LIBS fluidize_coupling)
fluidize_add_test(test_fluidization_analysis SOURCES test_fluidization_analysis.cpp LIBS fluidize_dem fluidize_fluid)

add_executable(compare_checkpoints tools/compare_checkpoints.cpp)
target_link_libraries(compare_checkpoints PRIVATE fluidize_io)
fluidize_project_target(compare_checkpoints)
add_executable(damage_checkpoint tools/damage_checkpoint.cpp)
target_link_libraries(damage_checkpoint PRIVATE fluidize_io)
fluidize_project_target(damage_checkpoint)

# The command line as a user meets it: exit codes and messages.
add_test(NAME cli_info COMMAND fluidize info)
set_tests_properties(cli_info PROPERTIES PASS_REGULAR_EXPRESSION "Kokkos [0-9]+\\.[0-9]+.*Threads: [0-9]+")
add_test(NAME cli_help COMMAND fluidize --help)
set_tests_properties(cli_help PROPERTIES PASS_REGULAR_EXPRESSION "info.*run.*bench")
add_test(NAME cli_unknown_subcommand COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize> -DARGS=bogus
         -DEXPECT_RC=2 -DEXPECT_TEXT=bogus -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
add_test(NAME cli_unknown_flag COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize> "-DARGS=info;--frobnicate"
         -DEXPECT_RC=2 -DEXPECT_TEXT=frobnicate -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")

if(FLUIDIZE_CUDA)
  add_library(probe_host_call_in_kernel OBJECT EXCLUDE_FROM_ALL probes/host_call_in_kernel.cpp)
  target_link_libraries(probe_host_call_in_kernel PRIVATE Kokkos::kokkos)
  fluidize_project_target(probe_host_call_in_kernel)
endif()

if(OPENMP IN_LIST Kokkos_DEVICES)
  add_test(NAME cli_info_openmp_2t COMMAND fluidize info)
  set_tests_properties(cli_info_openmp_2t PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2"
    PASS_REGULAR_EXPRESSION "Default execution space: OpenMP\nThreads: 2\n")
  # Kokkos's own option, anywhere on the line, as the README says; it wins over the environment.
  add_test(NAME cli_info_kokkos_threads_option COMMAND fluidize info --kokkos-threads=1)
  set_tests_properties(cli_info_kokkos_threads_option PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2"
    PASS_REGULAR_EXPRESSION "Default execution space: OpenMP\nThreads: 1\n")
endif()
add_test(NAME cli_help_exit_status_table COMMAND fluidize --help)
set_tests_properties(cli_help_exit_status_table PROPERTIES PASS_REGULAR_EXPRESSION "Exit status:.*2 +bad command line.*130")

# Whole runs through the command line: determinism across thread counts, restart identity.
set(_tiny "${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-packing.yaml")
foreach(mode threads restart)
  add_test(NAME cli_run_identical_${mode}
           COMMAND "${CMAKE_COMMAND}" -DFLUIDIZE=$<TARGET_FILE:fluidize> -DCOMPARE=$<TARGET_FILE:compare_checkpoints>
                   -DCASE=${_tiny} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_${mode} -DSTEPS=3000 -DMODE=${mode}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_compare.cmake")
  set_tests_properties(cli_run_identical_${mode} PROPERTIES PROCESSORS 2)
endforeach()
# The same with van der Waals cohesion between particles and with the walls.
foreach(mode threads restart)
  add_test(NAME cli_run_identical_cohesive_${mode}
           COMMAND "${CMAKE_COMMAND}" -DFLUIDIZE=$<TARGET_FILE:fluidize> -DCOMPARE=$<TARGET_FILE:compare_checkpoints>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-cohesive-packing.yaml
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_cohesive_${mode} -DSTEPS=3000 -DMODE=${mode}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_compare.cmake")
  set_tests_properties(cli_run_identical_cohesive_${mode} PROPERTIES PROCESSORS 2)
endforeach()
# The same for a coupled gas-particle run; the restart splits a gas step's DEM sub-steps.
# And with the k-epsilon model, whose k and e travel in the checkpoint, and with a velocity sweep.
foreach(gas_case tiny-gas tiny-gas-k-epsilon tiny-gas-sweep)
  string(REPLACE "tiny-gas" "cli_gas" _name "${gas_case}")
  string(REPLACE "-" "_" _name "${_name}")
  foreach(mode threads restart)
    add_test(NAME ${_name}_run_identical_${mode}
             COMMAND "${CMAKE_COMMAND}" -DFLUIDIZE=$<TARGET_FILE:fluidize> -DCOMPARE=$<TARGET_FILE:compare_checkpoints>
                     -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/${gas_case}.yaml
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${_name}_${mode} -DSTEPS=3010 -DMODE=${mode}
                     -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_compare.cmake")
    set_tests_properties(${_name}_run_identical_${mode} PROPERTIES PROCESSORS 2)
  endforeach()
endforeach()
# The pseudo-steady hold stops at the same step straight and across a restart at step 15,000;
# a sweep held until steady (its second level ends early, near step 9500) the same.
foreach(mode threads restart)
  add_test(NAME cli_gas_sweep_hold_run_identical_${mode}
           COMMAND "${CMAKE_COMMAND}" -DFLUIDIZE=$<TARGET_FILE:fluidize> -DCOMPARE=$<TARGET_FILE:compare_checkpoints>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-gas-sweep-hold.yaml
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_gas_sweep_hold_${mode} -DSTEPS=30000 -DMODE=${mode}
                   -DEXPECT_STATUS=sweep_complete -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_compare.cmake")
  set_tests_properties(cli_gas_sweep_hold_run_identical_${mode} PROPERTIES PROCESSORS 2)
  add_test(NAME cli_gas_hold_run_identical_${mode}
           COMMAND "${CMAKE_COMMAND}" -DFLUIDIZE=$<TARGET_FILE:fluidize> -DCOMPARE=$<TARGET_FILE:compare_checkpoints>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-gas-hold.yaml
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_gas_hold_${mode} -DSTEPS=30000 -DMODE=${mode}
                   -DEXPECT_STATUS=steady -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_compare.cmake")
  set_tests_properties(cli_gas_hold_run_identical_${mode} PROPERTIES PROCESSORS 2)
endforeach()
add_test(NAME cli_run_bad_case COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=run;${CMAKE_CURRENT_SOURCE_DIR}/cases/bad-unknown-key.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_bad"
         -DEXPECT_RC=2 "-DEXPECT_TEXT=material.youngs_moduls: unknown key"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
add_test(NAME cli_run_bad_cohesion COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=run;${CMAKE_CURRENT_SOURCE_DIR}/cases/bad-cohesion.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_bad_cohesion"
         -DEXPECT_RC=2 "-DEXPECT_TEXT=cohesion.h_max: must be above cohesion.h_min"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
add_test(NAME cli_vdw_tables COMMAND "${CMAKE_COMMAND}" -DFLUIDIZE=$<TARGET_FILE:fluidize>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_vdw -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/vdw_tables.cmake")
add_test(NAME cli_run_bad_gas_cells COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=run;${CMAKE_CURRENT_SOURCE_DIR}/cases/bad-gas-cells.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_bad_gas"
         -DEXPECT_RC=2 "-DEXPECT_TEXT=gas.cells: cells of .* narrower than the longest particle"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
add_test(NAME cli_run_bad_gas_step COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=run;${CMAKE_CURRENT_SOURCE_DIR}/cases/bad-gas-step.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_bad_gas_step"
         -DEXPECT_RC=2 "-DEXPECT_TEXT=gas.dem_steps_per_gas_step: the gas step .* exceeds the stable bound"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
add_test(NAME cli_run_bad_sweep COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=run;${CMAKE_CURRENT_SOURCE_DIR}/cases/bad-sweep.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_bad_sweep"
         -DEXPECT_RC=2 "-DEXPECT_TEXT=gas.sweep.hold_time: .* is shorter than two gas steps"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
# `fluidize bench` on a small bed: its row keeps the columns scripts/bench-liggghts.sh reads (4th
# contacts per particle, 6th the rate), and the spheroid kernel leaves some candidates unread.
add_test(NAME cli_bench_small_bed COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=bench;--particles;200;--steps;20;--settle-time;0.02;--alpha;2.5;--bed-dir;${CMAKE_CURRENT_BINARY_DIR}/cli_bench_beds"
         -DEXPECT_RC=0
         "-DEXPECT_TEXT=\\| 2.5 \\| 200 \\| [0-9]+ \\| [0-9.]+ \\| [0-9]+ \\| [0-9.]+ M \\| [0-9]+ % \\| [0-9]+ % \\| [0-9]+ % \\| [0-9]+ % \\| [1-9][0-9]* % \\|"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
# A bed tiled along its periodic thickness (--tile-y): three copies of the 200, DEM alone and
# coupled (one column of gas cells per copy).
add_test(NAME cli_bench_tiled_bed COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=bench;--particles;200;--steps;20;--settle-time;0.02;--alpha;2.5;--tile-y;3;--bed-dir;${CMAKE_CURRENT_BINARY_DIR}/cli_bench_tiled_beds"
         -DEXPECT_RC=0 "-DEXPECT_TEXT=\\| 2.5 \\| 600 \\| [0-9]+ \\| [0-9.]+ \\| [0-9]+ \\| [0-9.]+ M \\|"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
add_test(NAME cli_bench_tiled_bed_coupled COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=bench;--particles;200;--steps;40;--settle-time;0.02;--alpha;2.5;--tile-y;2;--gas-velocity;0.5;--dem-steps-per-gas-step;10;--bed-dir;${CMAKE_CURRENT_BINARY_DIR}/cli_bench_tiled_beds_coupled"
         -DEXPECT_RC=0 "-DEXPECT_TEXT=\\| 2.5 \\| 400 \\| [0-9]+ \\| 0.5 \\| 10 \\|"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
# The coarse-bed acceptance of the gas coupling: below U_mf the fixed bed follows the drag law's
# fixed-bed curve, above it the pressure drop carries the buoyant weight less what the floor and
# walls carry, and the particles' momentum balance closes. CI runs the short bed (3000 spheres,
# label acceptance, a few minutes); scripts/validate.sh runs the full one (12,000 spheres, about
# 35 minutes on 2 cores, label validation) and records its figures in docs/validation.md. OpenMP
# builds only: the sanitizer build would take hours.
if(FLUIDIZE_KOKKOS_BACKEND STREQUAL "openmp")
  foreach(_run "acceptance;short_bed;${CMAKE_CURRENT_SOURCE_DIR}/cases/short-bed-pressure-curve.yaml;0.93;1800"
               "validation;coarse_bed;${PROJECT_SOURCE_DIR}/examples/coarse-bed-pressure-curve.yaml;0.97;4500")
    list(GET _run 0 _label)
    list(GET _run 1 _bed)
    list(GET _run 2 _case)
    list(GET _run 3 _weight_lo)
    list(GET _run 4 _timeout)
    add_test(NAME ${_label}_${_bed}_pressure_curve
             COMMAND "${CMAKE_COMMAND}" -DFLUIDIZE=$<TARGET_FILE:fluidize> -DCASE=${_case}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${_label}_${_bed}
                     -DWEIGHT_LO=${_weight_lo} -DWEIGHT_HI=1.03 -DLAW_LO=0.9 -DLAW_HI=1.0
                     -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/coarse_bed_acceptance.cmake")
    set_tests_properties(${_label}_${_bed}_pressure_curve PROPERTIES PROCESSORS 2 TIMEOUT ${_timeout} LABELS ${_label})
  endforeach()
endif()
add_test(NAME cli_run_missing_case COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=run;no-such-case.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_missing"
         -DEXPECT_RC=2 "-DEXPECT_TEXT=no-such-case.yaml" -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
add_test(NAME cli_run_dt_above_bound COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=run;${CMAKE_CURRENT_SOURCE_DIR}/cases/bad-dt.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_dt"
         -DEXPECT_RC=2 "-DEXPECT_TEXT=time.dt: .* above the safe bound" -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
add_test(NAME cli_run_sigterm_checkpoint_restart
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/signal_and_restart.sh" $<TARGET_FILE:fluidize> ${_tiny}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_signal)
# Nothing lost, nothing mixed: one run per output directory, a full disk, damaged checkpoints,
# extreme inputs, and restarts after SIGKILL at random moments (tests/cli/*.sh, each says what).
function(add_cli_script_test name script)
  add_test(NAME ${name} COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/${script}" $<TARGET_FILE:fluidize> ${ARGN}
                                     ${CMAKE_CURRENT_BINARY_DIR}/${name})
endfunction()
add_cli_script_test(cli_forces_compare forces_compare.sh $<TARGET_FILE:damage_checkpoint>
                    ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-cohesive-packing.yaml
                    ${_tiny})
add_cli_script_test(cli_run_one_run_per_directory one_run_per_directory.sh ${_tiny}
                    ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-cohesive-packing.yaml)
add_cli_script_test(cli_run_still_gas_pour still_gas_pour.sh ${CMAKE_CURRENT_SOURCE_DIR}/cases/still-gas-pour.yaml)
add_cli_script_test(cli_run_full_disk full_disk.sh ${_tiny})
set_tests_properties(cli_run_full_disk PROPERTIES SKIP_RETURN_CODE 77)
add_cli_script_test(cli_run_damaged_checkpoint_refused damaged_checkpoint_refused.sh $<TARGET_FILE:damage_checkpoint>
                    ${_tiny})
add_cli_script_test(cli_run_extreme_inputs_refused extreme_inputs_refused.sh ${_tiny})
add_cli_script_test(cli_run_kill_and_restart_loop kill_and_restart_loop.sh $<TARGET_FILE:compare_checkpoints> ${_tiny})
add_cli_script_test(cli_run_from_packing run_from_packing.sh $<TARGET_FILE:compare_checkpoints> ${_tiny})
add_cli_script_test(cli_experiment_resume experiment_resume.sh $<TARGET_FILE:compare_checkpoints>
                    ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-experiment/experiment.yaml)
add_cli_script_test(cli_experiment_grid experiment_grid.sh ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-experiment/grid.yaml)
# The structure outputs (clusters, forces taken apart, render) of a coupled run, and the picture
# `fluidize render` draws, pixel by pixel.
add_cli_script_test(cli_structure_outputs structure_outputs.sh ${CMAKE_CURRENT_SOURCE_DIR}/cases/tiny-gas-snapshots.yaml)
set_tests_properties(cli_structure_outputs PROPERTIES PROCESSORS 2 SKIP_RETURN_CODE 77)
add_test(NAME cli_render_pixels COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_pixels.py
                                        ${PROJECT_SOURCE_DIR}/scripts/render-snapshot.py ${CMAKE_CURRENT_BINARY_DIR}/cli_render_pixels)
set_tests_properties(cli_render_pixels PROPERTIES SKIP_RETURN_CODE 77)
if(FLUIDIZE_KOKKOS_BACKEND STREQUAL "openmp")
  add_cli_script_test(validation_coarse_experiment coarse_experiment_validation.sh
                      ${PROJECT_SOURCE_DIR}/examples/experiments/coarse-spheres/experiment.yaml)
  set_tests_properties(validation_coarse_experiment PROPERTIES PROCESSORS 2 TIMEOUT 1800 LABELS validation)
  add_cli_script_test(acceptance_coarse_experiment coarse_experiment_validation.sh
                      ${CMAKE_CURRENT_SOURCE_DIR}/cases/coarse-experiment-short.yaml)
  set_tests_properties(acceptance_coarse_experiment PROPERTIES PROCESSORS 2 TIMEOUT 1200 LABELS acceptance)
endif()
set_tests_properties(cli_run_kill_and_restart_loop PROPERTIES PROCESSORS 2)
add_test(NAME cli_run_overlap_guard COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=run;${CMAKE_CURRENT_SOURCE_DIR}/cases/guard-overlap.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_guard;-q;--overwrite"
         -DEXPECT_RC=1 "-DEXPECT_TEXT=run stopped at step [0-9]+ .*particle [0-9]+ overlaps .*failure_checkpoint.h5"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
add_test(NAME cli_run_approach_speed_guard COMMAND "${CMAKE_COMMAND}" -DCMD=$<TARGET_FILE:fluidize>
         "-DARGS=run;${CMAKE_CURRENT_SOURCE_DIR}/cases/guard-approach.yaml;-o;${CMAKE_CURRENT_BINARY_DIR}/cli_guard_approach;-q;--overwrite"
         -DEXPECT_RC=1 "-DEXPECT_TEXT=run stopped at step [0-9]+ .*two surfaces met at [0-9.]+ m/s.*Set time.approach_speed to at least"
         -P "${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake")
# The longest command-line runs: the optimised builds (openmp, clang) run them; the sanitizer
# build, five to ten times slower, leaves them out (its preset excludes the label), since the
# restart and output code they drive is also driven by the shorter cli_* tests it does run.
set_property(TEST cli_run_kill_and_restart_loop cli_experiment_grid cli_experiment_resume cli_structure_outputs
                  cli_gas_sweep_hold_run_identical_restart cli_gas_sweep_hold_run_identical_threads
                  cli_gas_hold_run_identical_restart cli_gas_hold_run_identical_threads cli_bench_tiled_bed_coupled
                  cli_run_still_gas_pour
             APPEND PROPERTY LABELS long_cli)
