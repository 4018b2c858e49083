#include "exporters/attention_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/atomic_file.h"
#include "exporters/internal/png.h"

namespace reactgan {

namespace {
void check(const std::vector<float>& weights, int frames) {
  if (frames <= 0 || weights.size() != static_cast<size_t>(frames) * frames)
    throw std::invalid_argument("attention map: expected frames x frames weights");
}
}  // namespace

void write_attention_csv(const std::string& path, const std::vector<float>& weights, int frames) {
  check(weights, frames);
  std::string text = "b_frame";
  for (int s = 0; s < frames; ++s) text += ",a" + std::to_string(s);
  text += '\n';
  char cell[32];
  for (int t = 0; t < frames; ++t) {
    text += std::to_string(t);
    for (int s = 0; s < frames; ++s) {
      std::snprintf(cell, sizeof cell, ",%.6g", weights[static_cast<size_t>(t) * frames + s]);
      text += cell;
    }
    text += '\n';
  }
  write_file_atomically(path, text);
}

void write_attention_png(const std::string& path, const std::vector<float>& weights, int frames) {
  check(weights, frames);
  const int scale = std::max(1, (256 + frames - 1) / frames);
  const int size = frames * scale;
  std::vector<uint8_t> rgb(static_cast<size_t>(size) * size * 3);
  for (int t = 0; t < frames; ++t) {
    const float* row = &weights[static_cast<size_t>(t) * frames];
    const float peak = std::max(*std::max_element(row, row + frames), 1e-12f);
    for (int s = 0; s < frames; ++s) {
      const float v = std::clamp(row[s] / peak, 0.0f, 1.0f);
      // A short dark-blue -> magenta -> yellow ramp.
      const uint8_t r = static_cast<uint8_t>(255 * std::sqrt(v));
      const uint8_t g = static_cast<uint8_t>(255 * v * v);
      const uint8_t b = static_cast<uint8_t>(
          255 * (0.35f + 0.65f * std::sin(3.14159f * v)) * (1 - v * v) + 40 * v);
      for (int y = t * scale; y < (t + 1) * scale; ++y)
        for (int x = s * scale; x < (s + 1) * scale; ++x) {
          uint8_t* pixel = &rgb[(static_cast<size_t>(y) * size + x) * 3];
          pixel[0] = r, pixel[1] = g, pixel[2] = b;
        }
    }
  }
  write_file_atomically(path, encode_png_rgb(size, size, rgb));
}

}  // namespace reactgan
