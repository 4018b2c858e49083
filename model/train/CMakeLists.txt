# The LibTorch side of the model: modules, losses, trainer, evaluation. The headers the
# CLI includes (trainer.h, reaction_model.h, evaluation.h) are free of
# torch includes, so only this library's translation units pay LibTorch's compile time.
add_library(reactgan_train
  attention.cpp
  batch.cpp
  classifier.cpp
  compute_threads.cpp
  crossval_report.cpp
  gradient_group.cpp
  discriminator.cpp
  evaluation.cpp
  flops.cpp
  fused_attention.cpp
  fused_decoder.cpp
  fused_encoder.cpp
  decoder_frames.cpp
  generator.cpp
  generator_io.cpp
  losses.cpp
  lstm_cell.cpp
  nearest_neighbour.cpp
  reaction_model.cpp
  trainer.cpp
  training_log.cpp)
target_link_libraries(reactgan_train
  PUBLIC reactgan_core reactgan_datasets reactgan_runtime ${TORCH_LIBRARIES}
  PRIVATE nlohmann_json::nlohmann_json reactgan_warnings)
target_compile_options(reactgan_train PRIVATE ${TORCH_CXX_FLAGS})
# at::parallel_for is a header template: without OpenMP in our own translation units it
# runs every range on one thread (ATen's INTRA_OP_PARALLEL follows _OPENMP), so the fused
# recurrences' batch shards would never run side by side.
find_package(OpenMP REQUIRED)
target_link_libraries(reactgan_train PRIVATE OpenMP::OpenMP_CXX)
