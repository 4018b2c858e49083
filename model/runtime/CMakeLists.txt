# The LibTorch-free part of the model: the safetensors format and the generator's forward
# pass in Eigen (what a game engine links).
add_library(reactgan_runtime decoder_frame.cpp decoder_step.cpp lstm_weights.cpp model_config.cpp reaction_noise.cpp live_reactor.cpp motion_gate.cpp hand_reach.cpp reaction_pipeline.cpp settle.cpp runtime_generator.cpp safetensors.cpp small_gemm.cpp stream_resampler.cpp streaming_reactor.cpp)
target_link_libraries(reactgan_runtime PUBLIC reactgan_core PRIVATE nlohmann_json::nlohmann_json reactgan_warnings)
