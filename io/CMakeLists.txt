add_library(fluidize_io
  case_file.cpp
  checkpoint.cpp
  file_hash.cpp
  file_write.cpp
  json_writer.cpp
  output_directory.cpp
  snapshot_writer.cpp
  timeseries.cpp
)
target_link_libraries(fluidize_io PUBLIC fluidize_core yaml-cpp fluidize_hdf5)
fluidize_project_target(fluidize_io)
