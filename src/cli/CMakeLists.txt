# The subcommands as libraries, so tests can drive them without spawning the binaries.
# Option parsing and printing only: the work is in pipeline/ and the libraries below it.

# reactgan's commands: no LibTorch anywhere below them.
add_library(reactgan_cli_commands
  app.cpp
  convert_command.cpp
  data_options.cpp
  export_command.cpp
  export_options.cpp
  info_command.cpp
  progress.cpp
  react_command.cpp
  rig_command.cpp
  summary_table.cpp
  synth_command.cpp
  training_launcher.cpp)
target_link_libraries(reactgan_cli_commands
  PUBLIC reactgan_pipeline reactgan_datasets CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json reactgan_warnings)

# reactgan-train's commands: LibTorch.
add_library(reactgan_cli_training
  crossval_charts.cpp
  crossval_command.cpp
  demo_command.cpp
  eval_command.cpp
  model_options.cpp
  training_progress.cpp
  train_command.cpp
  worker_launcher.cpp)
target_link_libraries(reactgan_cli_training
  PUBLIC reactgan_cli_commands reactgan_train PRIVATE nlohmann_json::nlohmann_json reactgan_warnings)

add_executable(reactgan main.cpp)
target_link_libraries(reactgan PRIVATE reactgan_cli_commands reactgan_warnings)
add_executable(reactgan-train train_main.cpp)
target_link_libraries(reactgan-train PRIVATE reactgan_cli_training reactgan_warnings)
