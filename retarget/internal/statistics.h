#pragma once
// Robust summaries of per-frame measurements (bone lengths, contact spots).
#include <algorithm>
#include <vector>

namespace reactgan {

// The upper median; values must not be empty.
inline float median(std::vector<float> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace reactgan
