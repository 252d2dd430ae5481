add_executable(fluidize main.cpp commands.cpp command_info.cpp
               case_setup.cpp run_driver.cpp dem_checkpoint.cpp gas_state_io.cpp gas_run_report.cpp command_bench.cpp command_vdw.cpp vdw_figures.cpp)
target_compile_definitions(fluidize PRIVATE FLUIDIZE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
target_link_libraries(fluidize PRIVATE fluidize_cfd_dem fluidize_io CLI11::CLI11)
fluidize_project_target(fluidize)
install(TARGETS fluidize RUNTIME DESTINATION bin)
