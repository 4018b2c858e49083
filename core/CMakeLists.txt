add_library(reactgan_core
  atomic_file.cpp
  body_size.cpp
  rest_pose_start.cpp
  contact_metrics.cpp
  error.cpp
  feature_metrics.cpp
  json_depth.cpp
  metrics.cpp
  motion.cpp
  normalisation.cpp
  reaction_metrics.cpp
  skeleton.cpp)
target_include_directories(reactgan_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reactgan_core PUBLIC Eigen3::Eigen PRIVATE reactgan_warnings)
