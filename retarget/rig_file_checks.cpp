#include "retarget/rig_file_checks.h"

#include <cctype>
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

// A binary glTF's JSON chunk, its lengths checked.
std::string glb_json(const std::string& path, const std::string& bytes) {
  if (bytes.size() < 20 || u32(bytes, 8) != bytes.size() || u32(bytes, 12) > bytes.size() - 20)
    throw InputError(path + ": a binary glTF whose declared length does not match the file (" +
                     std::to_string(bytes.size()) + " bytes)");
  return bytes.substr(20, u32(bytes, 12));
}

// Where the tag that starts at from ends ('>'), quotes and [brackets] respected (an
// attribute may hold '>', a DOCTYPE an internal subset); npos when it never does.
size_t tag_end(const std::string& text, size_t from) {
  char quote = 0;
  int brackets = 0;
  for (size_t at = from; at < text.size(); ++at) {
    const char c = text[at];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[') {
      ++brackets;
    } else if (c == ']') {
      --brackets;
    } else if (c == '>' && brackets <= 0) {
      return at;
    }
  }
  return std::string::npos;
}

// XML is text: UTF-8 (or ASCII) without control characters but tab and line ends. Assimp's
// Collada reader took 14 stray bytes inside a <p> list as an index and allocated 23 GB.
void check_xml_characters(const std::string& path, const std::string& text) {
  long line = 1;
  for (size_t at = 0; at < text.size(); ++at) {
    const auto byte = static_cast<unsigned char>(text[at]);
    if (byte == '\n') ++line;
    int continuation = byte < 0x80           ? 0
                       : (byte >> 5) == 0x6  ? 1
                       : (byte >> 4) == 0xE  ? 2
                       : (byte >> 3) == 0x1E ? 3
                                             : -1;
    bool bad = continuation < 0 || (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r');
    for (int k = 1; !bad && k <= continuation; ++k)
      bad = at + k >= text.size() || (static_cast<unsigned char>(text[at + k]) >> 6) != 0x2;
    if (bad)
      throw InputError(at_place(path, line,
                                "not XML text (a byte that is neither UTF-8 nor an "
                                "XML character)"));
    at += static_cast<size_t>(continuation > 0 ? continuation : 0);
  }
}

// Element nesting of an XML file (Collada), by XML's own lexical structure: comments,
// CDATA, processing instructions and declarations are skipped whole (markup inside them
// does not nest or close anything), quotes are respected, and a closing tag with nothing
// open is malformed.
void check_xml_depth(const std::string& path, const std::string& text) {
  check_xml_characters(path, text);
  auto past = [&](size_t from, const std::string& close) {
    const size_t end = text.find(close, from);
    return end == std::string::npos ? end : end + close.size();
  };
  int depth = 0;
  for (size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at)) {
    if (text.compare(at, 4, "<!--") == 0) {
      at = past(at + 4, "-->");
    } else if (text.compare(at, 9, "<![CDATA[") == 0) {
      at = past(at + 9, "]]>");
    } else if (text.compare(at, 2, "<?") == 0) {
      at = past(at + 2, "?>");
    } else {
      const size_t end = tag_end(text, at + 1);
      if (end == std::string::npos) return;  // truncated: Assimp says so
      const bool declaration = text[at + 1] == '!', closing = text[at + 1] == '/';
      if (closing && --depth < 0)
        throw InputError(path + ": malformed XML (a closing tag with no element open)");
      if (!declaration && !closing && text[end - 1] != '/' && ++depth > kMaxRigDepth)
        too_deep(path, "the XML");
      at = end + 1;
    }
    if (at == std::string::npos) return;
  }
}

void check_brace_depth(const std::string& path, const std::string& text, const char* what) {
  int depth = 0;
  for (char c : text) {
    if (c == '{' && ++depth > kMaxRigDepth) too_deep(path, what);
    if (c == '}') --depth;
  }
}

// ASCII FBX by its tokens: strings ("...") and comments (; to the end of the line) are
// skipped; "Model:" anywhere else opens a model record (one per line or all on one line),
// and braces nest.
void check_fbx_ascii(const std::string& path, const std::string& text) {
  long models = 0;
  int depth = 0;
  for (size_t at = 0; at < text.size(); ++at) {
    const char c = text[at];
    if (c == '"') {
      at = text.find('"', at + 1);
      if (at == std::string::npos) return;
    } else if (c == ';') {
      at = text.find('\n', at);
      if (at == std::string::npos) return;
    } else if (c == '{' && ++depth > kMaxRigDepth) {
      too_deep(path, "the FBX");
    } else if (c == '}') {
      --depth;
    } else if (c == 'M' && text.compare(at, 6, "Model:") == 0 &&
               (at == 0 || !std::isalnum(static_cast<unsigned char>(text[at - 1]))) &&
               (at + 6 >= text.size() || text[at + 6] != ':') && ++models > kMaxFbxModels) {
      throw InputError(path + ": more than " + std::to_string(kMaxFbxModels) +
                       " models (nodes); no rig has that many");
    }
  }
}

uint64_t u64(const std::string& bytes, size_t at) {
  uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

// Binary FBX by its records: each is bounded by its end offset and nests its children
// before it; their nesting depth and the "Model" records are counted, walking iteratively.
void check_fbx_binary(const std::string& path, const std::string& bytes) {
  if (bytes.size() < 27) throw InputError(path + ": truncated FBX header");
  const bool wide = u32(bytes, 23) >= 7500;  // 64-bit record headers from FBX 7.5
  const size_t header = wide ? 25 : 13;
  auto field = [&](size_t at) { return wide ? u64(bytes, at) : u32(bytes, at); };
  std::vector<uint64_t> ends;  // end offsets of the records whose children are being walked
  long models = 0;
  for (size_t at = 27; at + header <= bytes.size();) {
    if (!ends.empty() && at >= ends.back()) {  // the parent's children are done
      at = ends.back();
      ends.pop_back();
      continue;
    }
    const uint64_t end = field(at);
    if (end == 0) {  // a null record closes a list of children (or the top level)
      if (ends.empty()) return;
      at = ends.back();
      ends.pop_back();
      continue;
    }
    const uint64_t names_at = at + header,
                   name_length = static_cast<unsigned char>(bytes[at + header - 1]);
    const uint64_t children = names_at + name_length + field(at + (wide ? 16 : 8));
    if (end <= at || end > bytes.size() || children > end || (!ends.empty() && end > ends.back()))
      throw InputError(path + ": malformed FBX (a record at byte " + std::to_string(at) +
                       " runs past its parent or the file)");
    if (bytes.compare(names_at, name_length, "Model") == 0 && name_length == 5 &&
        ++models > kMaxFbxModels)
      throw InputError(path + ": more than " + std::to_string(kMaxFbxModels) +
                       " models (nodes); no rig has that many");
    if (children < end) {
      ends.push_back(end);
      if (ends.size() > static_cast<size_t>(kMaxRigDepth)) too_deep(path, "the FBX");
      at = children;
    } else {
      at = end;
    }
  }
}

// FBX keeps its node tree in its connections: a chain of models may be as deep as there are
// models, so their number is bounded, and so is the records' own nesting.
void check_fbx_models(const std::string& path, const std::string& bytes) {
  if (bytes.compare(0, 18, "Kaydara FBX Binary") == 0)
    check_fbx_binary(path, bytes);
  else
    check_fbx_ascii(path, bytes);
}

}  // namespace

std::string check_rig_file(const std::string& path) {
  const uintmax_t size = std::filesystem::file_size(path);
  if (size > (uintmax_t{512} << 20)) throw InputError(path + ": a rig file over 512 MB");
  std::string bytes = read_all(path);
  const std::string extension = lowercase_extension(path);
  if (bytes.compare(0, 4, "glTF") == 0 || extension == ".gltf") {
    std::string json = bytes.compare(0, 4, "glTF") == 0 ? glb_json(path, bytes) : std::move(bytes);
    check_gltf_nodes(path, json);
    return json;
  }
  if (extension == ".dae" || extension == ".xml") check_xml_depth(path, bytes);
  if (extension == ".bvh") check_brace_depth(path, bytes, "the BVH hierarchy");
  if (extension == ".fbx") check_fbx_models(path, bytes);
  return "";
}

}  // namespace reactgan
