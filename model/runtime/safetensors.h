#pragma once
// The safetensors format (https://github.com/huggingface/safetensors): an 8-byte
// little-endian header length, a JSON header naming each tensor's dtype, shape and byte
// range, an optional "__metadata__" map of strings, then the raw little-endian data.
// Readable from Python with `safetensors.numpy.load_file`. Only F32 tensors are used here.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace reactgan {

struct NamedTensor {
  std::vector<int64_t> shape;
  std::vector<float> values;  // row-major
};

struct SafetensorsFile {
  std::map<std::string, NamedTensor> tensors;
  std::map<std::string, std::string> metadata;
};

// Serialises to the file format's bytes (tensors in name order).
std::string encode_safetensors(const SafetensorsFile& file);
// Atomic write (temp + rename).
void write_safetensors(const std::string& path, const SafetensorsFile& file);
// Throws InputError naming the path and what is wrong (truncated file, bad JSON header,
// unsupported dtype, byte ranges that do not match the shape).
SafetensorsFile read_safetensors(const std::string& path);

}  // namespace reactgan
