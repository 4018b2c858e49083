# The subcommands as a library, so tests can drive them without spawning the binary.
add_library(reactgan_cli_commands
  batch_convert.cpp
  character_files.cpp
  convert_command.cpp
  crossval_command.cpp
  data_source.cpp
  demo_command.cpp
  eval_command.cpp
  experiment_data.cpp
  export_command.cpp
  named_motion.cpp
  info_command.cpp
  model_options.cpp
  progress.cpp
  react_command.cpp
  rig_command.cpp
  summary_table.cpp
  synth_command.cpp
  training_progress.cpp
  train_command.cpp)
target_include_directories(reactgan_cli_commands PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(reactgan_cli_commands
  PUBLIC reactgan_datasets reactgan_train reactgan_retarget reactgan_exporters CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json reactgan_warnings)
target_compile_definitions(reactgan_cli_commands PRIVATE REACTGAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(reactgan main.cpp)
target_link_libraries(reactgan PRIVATE reactgan_cli_commands reactgan_warnings)
