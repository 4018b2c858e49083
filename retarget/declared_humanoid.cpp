#include "retarget/declared_humanoid.h"

#include <nlohmann/json.hpp>
#include <vector>

#include "core/json_depth.h"
#include "core/skeleton.h"

namespace reactgan {

namespace {

using Json = nlohmann::json;

// Node index -> name, for the nodes whose name no other node shares.
std::vector<std::string> unique_node_names(const Json& gltf) {
  std::vector<std::string> names;
  const auto nodes = gltf.find("nodes");
  if (nodes == gltf.end() || !nodes->is_array()) return names;
  std::map<std::string, int> uses;
  for (const Json& node : *nodes) {
    const auto name = node.is_object() ? node.find("name") : node.end();
    names.push_back(node.is_object() && name != node.end() && name->is_string()
                        ? name->get<std::string>()
                        : "");
    ++uses[names.back()];
  }
  for (std::string& name : names)
    if (uses[name] > 1) name.clear();
  return names;
}

// The node a declaration points at, by name; empty when it points nowhere usable.
std::string node_name(const Json& index, const std::vector<std::string>& names) {
  if (!index.is_number_integer()) return "";
  const long long i = index.get<long long>();
  return i >= 0 && i < static_cast<long long>(names.size()) ? names[i] : "";
}

void declare(DeclaredHumanoid& out, const Json& bone, const std::string& node) {
  if (bone.is_string() && !bone.get<std::string>().empty() && !node.empty())
    out.bones[bone.get<std::string>()] = node;
}

const Json* find_path(const Json& json, std::initializer_list<const char*> keys) {
  const Json* at = &json;
  for (const char* key : keys) {
    if (!at->is_object()) return nullptr;
    const auto next = at->find(key);
    if (next == at->end()) return nullptr;
    at = &*next;
  }
  return at;
}

// VRM 1.0: {"hips": {"node": 3}, ...}.
void read_vrm1(const Json& bones, const std::vector<std::string>& names, DeclaredHumanoid& out) {
  if (!bones.is_object()) return;
  for (const auto& [bone, value] : bones.items())
    if (value.is_object() && value.contains("node"))
      declare(out, Json(bone), node_name(value["node"], names));
}

// VRM 0.x: [{"bone": "hips", "node": 3}, ...].
void read_vrm0(const Json& bones, const std::vector<std::string>& names, DeclaredHumanoid& out) {
  if (!bones.is_array()) return;
  for (const Json& entry : bones)
    if (entry.is_object() && entry.contains("bone") && entry.contains("node"))
      declare(out, entry["bone"], node_name(entry["node"], names));
}

// Nodes whose extras say {"humanBone": "leftUpperArm"}.
void read_extras(const Json& gltf, const std::vector<std::string>& names, DeclaredHumanoid& out) {
  const Json* nodes = find_path(gltf, {"nodes"});
  if (!nodes || !nodes->is_array()) return;
  for (size_t i = 0; i < nodes->size(); ++i)
    if (const Json* bone = find_path((*nodes)[i], {"extras", "humanBone"}))
      declare(out, *bone, i < names.size() ? names[i] : "");
}

}  // namespace

DeclaredHumanoid declared_humanoid_in_gltf(const std::string& json_text,
                                           const std::string& source) {
  require_json_depth(json_text, source);
  DeclaredHumanoid out;
  const Json gltf = Json::parse(json_text, nullptr, false);
  if (gltf.is_discarded() || !gltf.is_object()) return out;
  const std::vector<std::string> names = unique_node_names(gltf);
  if (const Json* bones = find_path(gltf, {"extensions", "VRMC_vrm", "humanoid", "humanBones"})) {
    read_vrm1(*bones, names, out);
    out.format = "VRM 1.0";
  } else if (const Json* old = find_path(gltf, {"extensions", "VRM", "humanoid", "humanBones"})) {
    read_vrm0(*old, names, out);
    out.format = "VRM 0.x";
  } else {
    read_extras(gltf, names, out);
    out.format = "glTF extras";
  }
  if (out.bones.empty()) out.format.clear();
  return out;
}

DeclaredJoints declared_joints(const DeclaredHumanoid& declared) {
  DeclaredJoints out;
  if (declared.empty()) return out;
  out.format = declared.format;
  auto bone = [&](const char* name) {
    const auto at = declared.bones.find(name);
    return at == declared.bones.end() ? std::string() : at->second;
  };
  static const std::pair<int, const char*> kAsSbu[] = {{sbu::kHead, "head"},
                                                       {sbu::kNeck, "neck"},
                                                       {sbu::kLeftShoulder, "leftUpperArm"},
                                                       {sbu::kLeftElbow, "leftLowerArm"},
                                                       {sbu::kLeftHand, "leftHand"},
                                                       {sbu::kRightShoulder, "rightUpperArm"},
                                                       {sbu::kRightElbow, "rightLowerArm"},
                                                       {sbu::kRightHand, "rightHand"},
                                                       {sbu::kLeftHip, "leftUpperLeg"},
                                                       {sbu::kLeftKnee, "leftLowerLeg"},
                                                       {sbu::kLeftFoot, "leftFoot"},
                                                       {sbu::kRightHip, "rightUpperLeg"},
                                                       {sbu::kRightKnee, "rightLowerLeg"},
                                                       {sbu::kRightFoot, "rightFoot"}};
  out.sbu_joints.assign(sbu::kJointCount, "");
  for (const auto& [joint, name] : kAsSbu) out.sbu_joints[joint] = bone(name);
  out.pelvis = bone("hips");
  for (const char* name : {"spine", "chest", "upperChest"})
    if (!bone(name).empty()) out.spine.push_back(bone(name));
  return out;
}

}  // namespace reactgan
