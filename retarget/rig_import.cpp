#include "rig_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <cstring>
#include <fstream>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <functional>

#include "core/error.h"
#include "core/skeleton.h"

namespace reactgan {

namespace {

struct SceneNode {
  std::string name;
  int parent = -1;
  bool has_mesh = false;
  bool has_children = false;
  Eigen::Vector3f position;     // world, file units
  Eigen::Quaternionf rotation;  // world, scale removed
};

std::vector<SceneNode> flatten(const aiNode* root) {
  std::vector<SceneNode> nodes;
  std::function<void(const aiNode*, int, const aiMatrix4x4&)> visit =
      [&](const aiNode* node, int parent, const aiMatrix4x4& parent_world) {
        const aiMatrix4x4 world = parent_world * node->mTransformation;
        aiVector3D scaling, position;
        aiQuaternion rotation;
        world.Decompose(scaling, rotation, position);
        SceneNode flat;
        flat.name = node->mName.C_Str();
        flat.parent = parent;
        flat.has_mesh = node->mNumMeshes > 0;
        flat.has_children = node->mNumChildren > 0;
        flat.position = Eigen::Vector3f(position.x, position.y, position.z);
        flat.rotation =
            Eigen::Quaternionf(rotation.w, rotation.x, rotation.y, rotation.z).normalized();
        nodes.push_back(flat);
        const int self = static_cast<int>(nodes.size()) - 1;
        for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], self, world);
      };
  visit(root, -1, aiMatrix4x4());
  return nodes;
}

std::vector<int> ancestry(const std::vector<SceneNode>& nodes, int node) {
  std::vector<int> chain;
  for (; node >= 0; node = nodes[node].parent) chain.push_back(node);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Checks what Assimp would otherwise trust: a rig is at most 512 MB, and a binary glTF's
// header and chunk lengths fit the file (a 22-byte .glb claiming 4 GB made Assimp allocate
// it).
void check_rig_file(const std::string& path) {
  const uintmax_t size = std::filesystem::file_size(path);
  if (size > (uintmax_t{512} << 20)) throw InputError(path + ": a rig file over 512 MB");
  std::ifstream in(path, std::ios::binary);
  unsigned char header[20] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  if (in.gcount() < 12 || std::memcmp(header, "glTF", 4) != 0) return;
  auto u32 = [&](int at) {
    return static_cast<uint32_t>(header[at]) | static_cast<uint32_t>(header[at + 1]) << 8 |
           static_cast<uint32_t>(header[at + 2]) << 16 |
           static_cast<uint32_t>(header[at + 3]) << 24;
  };
  if (u32(8) != size || in.gcount() < 20 || u32(12) > size - 20)
    throw InputError(path + ": a binary glTF whose declared length does not match the file (" +
                     std::to_string(size) + " bytes)");
}

}  // namespace

UserRig load_user_rig(const std::string& path, const JointMapOverride& overrides) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such rig file");
  check_rig_file(path);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode)
    throw InputError(path + ": cannot read the rig (" + importer.GetErrorString() + ")");
  const std::vector<SceneNode> nodes = flatten(scene->mRootNode);
  std::vector<std::string> names;
  for (const SceneNode& node : nodes) names.push_back(node.name);
  const std::vector<int> mapped = map_to_sbu_joints(names, path, overrides);

  // The pelvis: the deepest node that both hips descend from.
  const std::vector<int> left = ancestry(nodes, mapped[sbu::kLeftHip]);
  const std::vector<int> right = ancestry(nodes, mapped[sbu::kRightHip]);
  int pelvis = -1;
  for (size_t i = 0; i < std::min(left.size(), right.size()) && left[i] == right[i]; ++i)
    pelvis = left[i];
  if (pelvis < 0 || pelvis == mapped[sbu::kLeftHip] || pelvis == mapped[sbu::kRightHip])
    throw InputError(path + ": the hips (" + names[mapped[sbu::kLeftHip]] + ", " +
                     names[mapped[sbu::kRightHip]] + ") do not hang from a common pelvis joint");
  for (int j = 0; j < sbu::kJointCount; ++j) {
    const std::vector<int> chain = ancestry(nodes, mapped[j]);
    if (std::find(chain.begin(), chain.end(), pelvis) == chain.end())
      throw InputError(path + ": " + names[mapped[j]] + " (" + sbu_skeleton().joint_names[j] +
                       ") is not below the pelvis " + names[pelvis]);
  }

  // The pelvis's subtree, in depth-first order (parents first), without mesh nodes.
  std::vector<int> rig_nodes = {pelvis};
  std::vector<int> to_rig(nodes.size(), -1);
  to_rig[pelvis] = 0;
  for (size_t n = pelvis + 1; n < nodes.size(); ++n) {
    const int parent = nodes[n].parent;
    if (parent < 0 || to_rig[parent] < 0) continue;
    if (nodes[n].has_mesh && !nodes[n].has_children) continue;
    to_rig[n] = static_cast<int>(rig_nodes.size());
    rig_nodes.push_back(static_cast<int>(n));
  }

  UserRig user;
  user.source = path;
  // Units: a standing character's pelvis-to-head distance is 0.5-0.9 m; centimetre files
  // (Mixamo FBX, many BVH) show it as 50-90.
  const float torso_height = (nodes[mapped[sbu::kHead]].position - nodes[pelvis].position).norm();
  if (torso_height < 1e-6f) throw InputError(path + ": the rig has no height (head on the pelvis)");
  user.unit_scale = torso_height > 5.0f ? 0.01f : 1.0f;
  Rig& rig = user.rig;
  for (size_t r = 0; r < rig_nodes.size(); ++r) {
    const SceneNode& node = nodes[rig_nodes[r]];
    rig.joint_names.push_back(node.name);
    const bool root = r == 0;
    rig.parents.push_back(root ? -1 : to_rig[node.parent]);
    const SceneNode* parent = root ? nullptr : &nodes[node.parent];
    rig.offsets.push_back(
        root ? Eigen::Vector3f::Zero()
             : Eigen::Vector3f(parent->rotation.conjugate() *
                               ((node.position - parent->position) * user.unit_scale)));
    rig.rest_rotations.push_back(
        root ? node.rotation : (parent->rotation.conjugate() * node.rotation).normalized());
    rig.end_sites.push_back(Eigen::Vector3f::Zero());
  }
  for (int j = 0; j < sbu::kJointCount; ++j) user.sbu_to_rig.push_back(to_rig[mapped[j]]);
  return user;
}

}  // namespace reactgan
