// A model's config, as the weights' metadata or config.json carry it (what react, eval and
// --resume trust): ModelConfig::from_json, then the sizes a generator would be built with.
#include "fuzz/fuzz_input.h"
#include "model/runtime/model_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  reactgan::fuzz::expect_clean([&] {
    const reactgan::ModelConfig config = reactgan::ModelConfig::from_json(text, "config.json");
    // What a checked config promises: sizes a generator can be allocated with.
    if (config.decoder_units <= 0 || config.part_units <= 0 || config.joints <= 0 ||
        config.batch_size <= 0 || !(config.learning_rate > 0))
      std::abort();
    (void)config.to_json();
  });
  return 0;
}
