// crossval's eval.json, as a resumed run reads back an earlier unit's report (a file a user
// or another program may have changed): read_unit_report, then the whole report built from it.
#include "fuzz/fuzz_input.h"
#include "model/train/crossval_report.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = reactgan::fuzz::input_file(data, size, "_eval.json");
  reactgan::fuzz::expect_clean([&] {
    const nlohmann::json unit = reactgan::read_unit_report(path);
    reactgan::crossval_markdown(reactgan::crossval_report("loso", {{1, unit}, {2, unit}}));
  });
  return 0;
}
