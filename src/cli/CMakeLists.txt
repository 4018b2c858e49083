# The subcommands as a library, so tests can drive them without spawning the binary.
add_library(reactgan_cli_commands
  data_source.cpp
  demo_command.cpp
  info_command.cpp
  progress.cpp
  summary_table.cpp
  synth_command.cpp)
target_include_directories(reactgan_cli_commands PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(reactgan_cli_commands PUBLIC reactgan_datasets CLI11::CLI11 PRIVATE reactgan_warnings)

add_executable(reactgan main.cpp)
target_link_libraries(reactgan PRIVATE reactgan_cli_commands reactgan_warnings)
