# The CFD-DEM step, above both the DEM (kernels/) and the gas (fluid/): the coupling scheme
# and the one step sequence that the run driver, the bench and the tests advance through.
add_library(fluidize_coupling cfd_dem_coupler.cpp)
target_link_libraries(fluidize_coupling PUBLIC fluidize_fluid fluidize_dem)
fluidize_project_target(fluidize_coupling)
