#pragma once
// A minimal PNG writer (8-bit RGB, uncompressed deflate blocks): enough for attention
// maps and previews without a libpng dependency. Every viewer and browser opens it.
#include <cstdint>
#include <string>
#include <vector>

namespace reactgan {

// rgb: width * height * 3 bytes, rows top to bottom.
std::string encode_png_rgb(int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace reactgan
