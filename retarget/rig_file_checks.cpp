#include "retarget/rig_file_checks.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/error.h"
#include "core/file_names.h"

namespace reactgan {

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

uint32_t u32(const std::string& bytes, size_t at) {
  uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);  // little-endian, as glTF and x86
  return value;
}

[[noreturn]] void too_deep(const std::string& path, const std::string& what) {
  throw InputError(path + ": " + what + " nests deeper than " + std::to_string(kMaxRigDepth) +
                   " levels; no rig is that deep (a file like this crashes the importer)");
}

// glTF's node tree: children in range, no node with two parents or in a cycle, at most
// kMaxRigDepth deep (walked with a queue: no recursion here either).
void check_gltf_nodes(const std::string& path, const std::string& json_text) {
  const nlohmann::json json = nlohmann::json::parse(json_text, nullptr, false);
  if (json.is_discarded() || !json.is_object()) return;  // Assimp reports bad JSON itself
  const auto nodes = json.find("nodes");
  if (nodes == json.end() || !nodes->is_array()) return;
  const size_t n = nodes->size();
  std::vector<int> parent(n, -1), depth(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const nlohmann::json& node = (*nodes)[i];
    if (!node.is_object() || !node.contains("children")) continue;
    const nlohmann::json& children = node["children"];
    if (!children.is_array()) continue;
    for (const nlohmann::json& child : children) {
      if (!child.is_number_integer() || child.get<long long>() < 0 ||
          child.get<long long>() >= static_cast<long long>(n))
        throw InputError(path + ": node " + std::to_string(i) + " has a child that is not a node");
      const size_t c = child.get<size_t>();
      if (parent[c] >= 0 || c == i)
        throw InputError(path + ": node " + std::to_string(c) +
                         " has two parents or is its own (the node tree must be a tree)");
      parent[c] = static_cast<int>(i);
    }
  }
  // Depths from the roots; nodes never reached are in a cycle.
  std::vector<size_t> queue;
  for (size_t i = 0; i < n; ++i)
    if (parent[i] < 0) queue.push_back(i);
  std::vector<std::vector<size_t>> children(n);
  for (size_t i = 0; i < n; ++i)
    if (parent[i] >= 0) children[parent[i]].push_back(i);
  for (size_t k = 0; k < queue.size(); ++k)
    for (size_t c : children[queue[k]]) {
      depth[c] = depth[queue[k]] + 1;
      if (depth[c] > kMaxRigDepth) too_deep(path, "the node tree");
      queue.push_back(c);
    }
  if (queue.size() != n) throw InputError(path + ": the nodes' children form a cycle");
}

void check_glb(const std::string& path, const std::string& bytes) {
  if (bytes.size() < 20 || u32(bytes, 8) != bytes.size() || u32(bytes, 12) > bytes.size() - 20)
    throw InputError(path + ": a binary glTF whose declared length does not match the file (" +
                     std::to_string(bytes.size()) + " bytes)");
  check_gltf_nodes(path, bytes.substr(20, u32(bytes, 12)));
}

// Element nesting of an XML file (Collada), by its tags: comments, declarations and
// self-closing tags do not nest.
void check_xml_depth(const std::string& path, const std::string& text) {
  int depth = 0;
  for (size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
    if (text.compare(at, 4, "<!--") == 0) {
      at = text.find("-->", at);
      if (at == std::string::npos) return;
      continue;
    }
    const char next = at + 1 < text.size() ? text[at + 1] : 0;
    if (next == '?' || next == '!') continue;
    if (next == '/') {
      --depth;
      continue;
    }
    const size_t end = text.find('>', at);
    if (end == std::string::npos) return;
    if (text[end - 1] == '/') continue;
    if (++depth > kMaxRigDepth) too_deep(path, "the XML");
  }
}

void check_brace_depth(const std::string& path, const std::string& text, const char* what) {
  int depth = 0;
  for (char c : text) {
    if (c == '{' && ++depth > kMaxRigDepth) too_deep(path, what);
    if (c == '}') --depth;
  }
}

// FBX keeps its node tree in its connections: a chain of models may be as deep as there are
// models, so their number is bounded (binary records are named "Model", length-prefixed;
// ASCII ones start a line "Model:").
void check_fbx_models(const std::string& path, const std::string& bytes) {
  const bool binary = bytes.compare(0, 18, "Kaydara FBX Binary") == 0;
  const std::string marker = binary ? std::string("\x05Model", 6) : std::string("Model:");
  long models = 0;
  for (size_t at = bytes.find(marker); at != std::string::npos; at = bytes.find(marker, at + 1)) {
    if (!binary) {  // ASCII: only "Model:" starting a line counts, not "Model::name"
      size_t before = at;
      while (before > 0 && (bytes[before - 1] == ' ' || bytes[before - 1] == '\t')) --before;
      if (before > 0 && bytes[before - 1] != '\n') continue;
    }
    if (++models > kMaxFbxModels)
      throw InputError(path + ": more than " + std::to_string(kMaxFbxModels) +
                       " models (nodes); no rig has that many");
  }
  if (!binary) check_brace_depth(path, bytes, "the FBX");
}

}  // namespace

void check_rig_file(const std::string& path) {
  const uintmax_t size = std::filesystem::file_size(path);
  if (size > (uintmax_t{512} << 20)) throw InputError(path + ": a rig file over 512 MB");
  const std::string bytes = read_all(path);
  const std::string extension = lowercase_extension(path);
  if (bytes.compare(0, 4, "glTF") == 0) return check_glb(path, bytes);
  if (extension == ".gltf") return check_gltf_nodes(path, bytes);
  if (extension == ".dae" || extension == ".xml") return check_xml_depth(path, bytes);
  if (extension == ".bvh") return check_brace_depth(path, bytes, "the BVH hierarchy");
  if (extension == ".fbx") return check_fbx_models(path, bytes);
}

}  // namespace reactgan
