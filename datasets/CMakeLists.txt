add_library(reactgan_datasets
  actor_roles.cpp
  body_pose.cpp
  data_source.cpp
  experiment_data.cpp
  dataset_summary.cpp
  folds.cpp
  motion_io.cpp
  interaction_script.cpp
  sbu_format.cpp
  sbu_reader.cpp
  sbu_writer.cpp
  synthetic.cpp)
target_link_libraries(reactgan_datasets PUBLIC reactgan_core PRIVATE nlohmann_json::nlohmann_json reactgan_warnings)
