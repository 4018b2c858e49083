#pragma once
// The attention map of a reaction (the paper's Fig. 6): rows are B's frames, columns A's.
#include <string>
#include <vector>

namespace reactgan {

// weights[t * frames + s]. CSV: one row per B frame, a header naming A's frames.
void write_attention_csv(const std::string& path, const std::vector<float>& weights, int frames);
// PNG: a cell per frame pair, scaled so that the map is at least 256 pixels wide, dark
// (low) to yellow (high) per row maximum.
void write_attention_png(const std::string& path, const std::vector<float>& weights, int frames);

}  // namespace reactgan
