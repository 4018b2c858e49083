# The reaction pipeline and dataset work behind the CLI, with no CLI11 and no LibTorch:
# reading any input, reacting with the runtime model, fitting and writing characters in
# each format, and batch commands over datasets. bench and examples use it directly.
add_library(reactgan_pipeline
  batch_convert.cpp
  batch_react.cpp
  character_files.cpp
  input_list.cpp
  model_location.cpp
  internal/bvh_motion.cpp
  internal/named_motion.cpp
  read_input.cpp
  reaction_files.cpp)
target_link_libraries(reactgan_pipeline
  PUBLIC reactgan_core reactgan_datasets reactgan_runtime reactgan_retarget reactgan_exporters
  PRIVATE nlohmann_json::nlohmann_json reactgan_warnings)
target_compile_definitions(reactgan_pipeline PRIVATE REACTGAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
