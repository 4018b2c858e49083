#include "model/runtime/safetensors.h"

#include <cmath>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/regular_file.h"

namespace reactgan {

namespace {
static_assert(sizeof(float) == 4, "safetensors F32 needs 32-bit floats");

// The number of elements, or -1 when a dimension is negative or the product passes `limit`
// (checked before multiplying, so it never overflows).
int64_t element_count(const std::vector<int64_t>& shape, int64_t limit) {
  int64_t n = 1;
  for (int64_t d : shape) {
    if (d < 0 || (d > 0 && n > limit / d)) return -1;
    n *= d;
  }
  return n;
}
}  // namespace

std::string encode_safetensors(const SafetensorsFile& file) {
  nlohmann::json header = nlohmann::json::object();
  uint64_t offset = 0;
  for (const auto& [name, tensor] : file.tensors) {
    const uint64_t bytes = tensor.values.size() * sizeof(float);
    header[name] = {
        {"dtype", "F32"}, {"shape", tensor.shape}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  if (!file.metadata.empty()) header["__metadata__"] = file.metadata;
  std::string json = header.dump();
  json.append((8 - json.size() % 8) % 8, ' ');  // the spec allows padding with spaces
  std::string out(8, '\0');
  const uint64_t length = json.size();
  for (int i = 0; i < 8; ++i) out[i] = static_cast<char>((length >> (8 * i)) & 0xff);
  out += json;
  out.reserve(out.size() + offset);
  for (const auto& [name, tensor] : file.tensors)
    out.append(reinterpret_cast<const char*>(tensor.values.data()),
               tensor.values.size() * sizeof(float));
  return out;
}

void write_safetensors(const std::string& path, const SafetensorsFile& file) {
  write_file_atomically(path, encode_safetensors(file));
}

namespace {

std::string read_whole_file(const std::string& path) {
  require_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(at_place(path, 0, "cannot open the model weights"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The JSON header: its 8-byte little-endian length, then the JSON. header_end is where the
// tensors' bytes start.
nlohmann::json parse_header(const std::string& bytes, const std::string& path, size_t& header_end) {
  if (bytes.size() < 8)
    throw InputError(at_place(path, 0, "not a safetensors file (shorter than its 8-byte header)"));
  uint64_t length = 0;
  for (int i = 0; i < 8; ++i)
    length |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[i])) << (8 * i);
  if (length > bytes.size() - 8)
    throw InputError(at_place(path, 0, "safetensors header runs past the end of the file"));
  header_end = 8 + length;
  try {
    return nlohmann::json::parse(bytes.begin() + 8, bytes.begin() + static_cast<long>(header_end));
  } catch (const nlohmann::json::exception& error) {
    throw InputError(
        at_place(path, 0, std::string("bad safetensors JSON header: ") + error.what()));
  }
}

// One tensor's entry: F32, its byte range exactly its shape's size and inside the file, and
// every value finite.
NamedTensor read_tensor(const std::string& bytes, size_t data_start, const std::string& name,
                        const nlohmann::json& entry, const std::string& path) {
  if (entry.at("dtype") != "F32")
    throw InputError(at_place(path, 0,
                              "tensor '" + name + "' has dtype " +
                                  entry.at("dtype").get<std::string>() +
                                  "; only F32 is supported"));
  NamedTensor tensor;
  tensor.shape = entry.at("shape").get<std::vector<int64_t>>();
  const auto offsets = entry.at("data_offsets").get<std::vector<uint64_t>>();
  const size_t data_size = bytes.size() - data_start;
  const int64_t count =
      element_count(tensor.shape, static_cast<int64_t>(data_size / sizeof(float)));
  if (count < 0)
    throw InputError(at_place(path, 0,
                              "tensor '" + name +
                                  "': byte range too short: its shape holds more values than "
                                  "the file"));
  const uint64_t expected = static_cast<uint64_t>(count) * sizeof(float);
  // Compared without adding to offsets: a huge offset must not wrap around.
  if (offsets.size() != 2 || offsets[1] < offsets[0] || offsets[1] > data_size ||
      offsets[1] - offsets[0] != expected)
    throw InputError(at_place(
        path, 0, "tensor '" + name + "': byte range does not match its shape or the file size"));
  tensor.values.resize(expected / sizeof(float));
  std::memcpy(tensor.values.data(), bytes.data() + data_start + offsets[0], expected);
  // Trained weights stay far below 1e6; a finite 3e38 would still make B infinite.
  for (float value : tensor.values)
    if (!std::isfinite(value) || std::abs(value) > 1e6f)
      throw InputError(at_place(
          path, 0, "tensor '" + name + "' holds NaN, infinite or absurd (beyond 1e6) weights"));
  return tensor;
}

}  // namespace

SafetensorsFile read_safetensors(const std::string& path) {
  const std::string bytes = read_whole_file(path);
  size_t data_start = 0;
  const nlohmann::json header = parse_header(bytes, path, data_start);
  SafetensorsFile file;
  for (const auto& [name, entry] : header.items()) {
    if (name == "__metadata__") {
      for (const auto& [key, value] : entry.items()) {
        if (!value.is_string())
          throw InputError(at_place(path, 0, "metadata '" + key + "' is not a string"));
        file.metadata[key] = value.get<std::string>();
      }
      continue;
    }
    try {
      file.tensors.emplace(name, read_tensor(bytes, data_start, name, entry, path));
    } catch (const nlohmann::json::exception& error) {
      throw InputError(at_place(path, 0, "tensor '" + name + "': " + error.what()));
    }
  }
  return file;
}

}  // namespace reactgan
