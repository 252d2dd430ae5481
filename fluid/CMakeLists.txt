# The gas phase: drag laws and sphericity (header-only), the staggered-grid gas solver and the
# particle-gas coupling, all in the DEM's execution space.
add_library(fluidize_fluid gas_solver.cpp k_epsilon.cpp particle_gas_coupling.cpp)
target_link_libraries(fluidize_fluid PUBLIC fluidize_kernels)
fluidize_project_target(fluidize_fluid)
