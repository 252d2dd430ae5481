find_package(Kokkos REQUIRED)
message(STATUS "Fluidize: Kokkos ${Kokkos_VERSION} from ${Kokkos_DIR}, devices: ${Kokkos_DEVICES}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 QUIET CONFIG)
if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE "${CLI11_INCLUDE_DIR}")
endif()
find_package(Threads REQUIRED)

# HDF5's imported target names differ across CMake versions: wrap them once.
add_library(fluidize_hdf5 INTERFACE)
target_include_directories(fluidize_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(fluidize_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
target_compile_definitions(fluidize_hdf5 INTERFACE ${HDF5_DEFINITIONS})

# Which Kokkos backends the tests are compiled for.
set(FLUIDIZE_TEST_BACKENDS "")
foreach(_dev SERIAL OPENMP CUDA)
  if(_dev IN_LIST Kokkos_DEVICES)
    list(APPEND FLUIDIZE_TEST_BACKENDS ${_dev})
  endif()
endforeach()
set(FLUIDIZE_CUDA OFF)
if(CUDA IN_LIST Kokkos_DEVICES)
  set(FLUIDIZE_CUDA ON)
  # A CUDA build's tests are the device ones: its host backend's binaries would never be
  # registered (the host builds test that backend) and doubled the build's compile time.
  set(FLUIDIZE_TEST_BACKENDS CUDA)
endif()
