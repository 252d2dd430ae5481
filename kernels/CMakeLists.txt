add_library(fluidize_kernels neighbor_list.cpp)
target_link_libraries(fluidize_kernels PUBLIC fluidize_core)
fluidize_project_target(fluidize_kernels)

# The DEM time loop and its set-up and analysis, on top of the device functions above.
add_library(fluidize_dem dem_solver.cpp dem_solver_state.cpp setup/particle_insertion.cpp setup/periodic_tiling.cpp analysis/packing_analysis.cpp
            analysis/fluidization_curve.cpp analysis/cluster_shapes.cpp)
target_link_libraries(fluidize_dem PUBLIC fluidize_kernels PRIVATE Eigen3::Eigen)
fluidize_project_target(fluidize_dem)
