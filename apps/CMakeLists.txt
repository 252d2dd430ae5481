add_executable(fluidize main.cpp commands.cpp command_info.cpp restart_validation.cpp packing_start.cpp
               experiment_plan.cpp experiment_grid.cpp experiment_results.cpp experiment_campaign.cpp experiment_queue.cpp command_experiment.cpp python_plot.cpp
               case_setup.cpp run_driver.cpp run_guards.cpp run_outputs.cpp bed_structure.cpp run_summary.cpp timeseries_row.cpp dem_checkpoint.cpp gas_state_io.cpp gas_run_report.cpp command_bench.cpp command_forces.cpp command_vdw.cpp vdw_figures.cpp)
target_compile_definitions(fluidize PRIVATE FLUIDIZE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
target_link_libraries(fluidize PRIVATE fluidize_coupling fluidize_io CLI11::CLI11)
fluidize_project_target(fluidize)
install(TARGETS fluidize RUNTIME DESTINATION bin)
