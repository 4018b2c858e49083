# The LibTorch-free part of the model: the safetensors format (and, with the runtime
# issue, the generator's forward pass in Eigen).
add_library(reactgan_runtime safetensors.cpp)
target_include_directories(reactgan_runtime PUBLIC ${PROJECT_SOURCE_DIR}/model)
target_link_libraries(reactgan_runtime PUBLIC reactgan_core PRIVATE nlohmann_json::nlohmann_json reactgan_warnings)
