#include "retarget/rig_import.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <pthread.h>
#include <assimp/Importer.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "core/file_names.h"
#include "core/skeleton.h"
#include "core/units.h"
#include "retarget/declared_humanoid.h"
#include "retarget/internal/isolated_call.h"
#include "retarget/rig_file_checks.h"
#include "retarget/skeleton_structure.h"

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

// The scene's nodes, parents first, with world transforms; walked with a stack, since a
// hierarchy may be 10,000 nodes deep.
std::vector<SceneNode> flatten(const aiNode* root) {
  std::vector<SceneNode> nodes;
  struct Pending {
    const aiNode* node;
    int parent;
    aiMatrix4x4 parent_world;
  };
  std::vector<Pending> stack = {{root, -1, aiMatrix4x4()}};
  while (!stack.empty()) {
    const Pending item = stack.back();
    stack.pop_back();
    const aiMatrix4x4 world = item.parent_world * item.node->mTransformation;
    aiVector3D scaling, position;
    aiQuaternion rotation;
    world.Decompose(scaling, rotation, position);
    SceneNode flat;
    flat.name = item.node->mName.C_Str();
    flat.parent = item.parent;
    flat.has_mesh = item.node->mNumMeshes > 0;
    flat.has_children = item.node->mNumChildren > 0;
    flat.position = Eigen::Vector3f(position.x, position.y, position.z);
    flat.rotation = Eigen::Quaternionf(rotation.w, rotation.x, rotation.y, rotation.z).normalized();
    nodes.push_back(flat);
    const int self = static_cast<int>(nodes.size()) - 1;
    for (unsigned c = item.node->mNumChildren; c-- > 0;)
      stack.push_back({item.node->mChildren[c], self, world});
  }
  return nodes;
}

// A VRM is a binary glTF under its own extension, which Assimp does not know: it reads the
// bytes as a .glb.
const aiScene* read_with(Assimp::Importer& importer, const std::string& path) {
  if (lowercase_extension(path) != ".vrm")
    return importer.ReadFile(path, aiProcess_ValidateDataStructure);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return importer.ReadFileFromMemory(bytes.data(), bytes.size(), aiProcess_ValidateDataStructure,
                                     "glb");
}

// Assimp reads on a thread with a 1 GB stack: its importers build node trees recursively,
// and an FBX's tree (in its connections) cannot be bounded before it is read as a glTF's
// can (rig_file_checks.h). The stack is address space; only what is used is memory.
std::vector<SceneNode> read_scene_here(const std::string& path) {
  struct Job {
    const std::string* path;
    std::vector<SceneNode> nodes;
    std::string error;
  } job{&path, {}, {}};
  auto run = [](void* argument) -> void* {
    Job& work = *static_cast<Job*>(argument);
    try {
      Assimp::Importer importer;
      // FBX's pivots (Maya's and 3ds Max's pre-rotations, Mixamo's downloads) folded into the
      // bones, not inserted as $AssimpFbx$ helper nodes between them.
      importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
      const aiScene* scene = read_with(importer, *work.path);
      if (!scene || !scene->mRootNode)
        work.error = "cannot read the rig (" + std::string(importer.GetErrorString()) + ")";
      else
        work.nodes = flatten(scene->mRootNode);
    } catch (const std::exception& error) {
      work.error = std::string("cannot read the rig (") + error.what() + ")";
    }
    return nullptr;
  };
  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  pthread_attr_setstacksize(&attributes, size_t{1} << 30);
  pthread_t thread;
  const int started = pthread_create(&thread, &attributes, run, &job);
  pthread_attr_destroy(&attributes);
  if (started != 0)
    run(&job);  // no thread to be had: read here
  else
    pthread_join(thread, nullptr);
  if (!job.error.empty()) throw InputError(path + ": " + job.error);
  return std::move(job.nodes);
}

// The nodes as bytes, to come back from the child that read them.
std::string serialise(const std::vector<SceneNode>& nodes) {
  std::string bytes;
  auto put = [&bytes](const void* data, size_t size) {
    bytes.append(static_cast<const char*>(data), size);
  };
  for (const SceneNode& node : nodes) {
    const uint32_t length = static_cast<uint32_t>(node.name.size());
    const int32_t parent = node.parent;
    const uint8_t flags = (node.has_mesh ? 1 : 0) | (node.has_children ? 2 : 0);
    const float numbers[7] = {node.position.x(), node.position.y(), node.position.z(),
                              node.rotation.w(), node.rotation.x(), node.rotation.y(),
                              node.rotation.z()};
    put(&length, 4), put(node.name.data(), length), put(&parent, 4), put(&flags, 1);
    put(numbers, sizeof numbers);
  }
  return bytes;
}

std::vector<SceneNode> deserialise(const std::string& bytes) {
  std::vector<SceneNode> nodes;
  size_t at = 0;
  auto take = [&](void* data, size_t size) {
    if (at + size > bytes.size()) throw std::runtime_error("truncated scene from the reader");
    std::memcpy(data, bytes.data() + at, size);
    at += size;
  };
  while (at < bytes.size()) {
    SceneNode node;
    uint32_t length = 0;
    int32_t parent = 0;
    uint8_t flags = 0;
    float numbers[7];
    take(&length, 4);
    node.name.resize(length);
    take(node.name.data(), length);
    take(&parent, 4), take(&flags, 1), take(numbers, sizeof numbers);
    node.parent = parent, node.has_mesh = flags & 1, node.has_children = flags & 2;
    node.position = Eigen::Vector3f(numbers[0], numbers[1], numbers[2]);
    node.rotation = Eigen::Quaternionf(numbers[3], numbers[4], numbers[5], numbers[6]);
    nodes.push_back(std::move(node));
  }
  return nodes;
}

// What a rig file may cost to read: address space for the 1 GB reading stack, Assimp and
// the scene.
constexpr size_t kRigReadAddressSpace = size_t{6} << 30;

// Assimp reads in a child process (internal/isolated_call.h): a file that crashes it or
// makes it allocate without bound is an error about the file, not the end of reactgan.
std::vector<SceneNode> read_scene(const std::string& path) {
  const IsolatedResult result =
      run_isolated([&path] { return serialise(read_scene_here(path)); }, kRigReadAddressSpace);
  if (result.threw) throw InputError(result.failure);
  if (!result.completed)
    throw InputError(path + ": cannot read the rig: Assimp's importer " + result.failure +
                     " on it (the file is malformed, or needs more than 6 GB)");
  return deserialise(result.output);
}

// Assimp's FBX helpers (LeftLeg_$AssimpFbx$_PreRotation, ..._Translation) where the pivots
// could not be folded: not bones, though they sit between them.
bool is_fbx_helper(const std::string& name) {
  return name.find("_$AssimpFbx$_") != std::string::npos;
}

// The skeleton Assimp's scene holds: every node but the mesh leaves and FBX helpers, whose
// children hang from the helper's own parent.
struct FileSkeleton {
  SkeletonGraph graph;
  std::vector<int> node_of;  // per graph joint, the scene node
};
FileSkeleton skeleton_of(const std::vector<SceneNode>& nodes) {
  FileSkeleton out;
  std::vector<int> joint_of(nodes.size(), -1);
  for (size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].has_mesh && !nodes[n].has_children) continue;
    if (is_fbx_helper(nodes[n].name)) {
      joint_of[n] = nodes[n].parent < 0 ? -1 : joint_of[nodes[n].parent];
      continue;
    }
    joint_of[n] = out.graph.size();
    out.node_of.push_back(static_cast<int>(n));
    out.graph.names.push_back(nodes[n].name);
    out.graph.parents.push_back(nodes[n].parent < 0 ? -1 : joint_of[nodes[n].parent]);
    out.graph.positions.push_back(nodes[n].position);
  }
  return out;
}

// The mapping of the file's joints onto reactgan's; a failure says how to write a map.
HumanoidLayout map_rig(const SkeletonGraph& graph, const std::string& path,
                       const JointMapOverride& overrides, const DeclaredJoints& declared) {
  try {
    return map_humanoid(graph, path, overrides, declared);
  } catch (const InputError& error) {
    throw InputError(std::string(error.what()) + ". `reactgan rig " + path +
                     " --write-map map.json` writes a map to edit; pass it with --map map.json");
  }
}

// The rig's root: the pelvis, or above it when a deform-only export hangs the body's bones
// from the armature; every mapped joint must hang from it.
int find_rig_root(const SkeletonGraph& graph, const HumanoidLayout& mapping,
                  const std::string& path) {
  const std::vector<int>& mapped = mapping.sbu_joints;
  int root = mapping.pelvis;
  for (int j : mapped) root = common_ancestor(graph.parents, root, j);
  for (const HumanoidLayout::IkTarget& target : mapping.ik_targets)
    if (const int above = common_ancestor(graph.parents, root, target.node); above >= 0)
      root = above;
  for (int j = 0; j < sbu::kJointCount; ++j)
    if (root < 0 || common_ancestor(graph.parents, root, mapped[j]) != root)
      throw InputError(path + ": " + graph.names[mapped[j]] + " (" + sbu_skeleton().joint_names[j] +
                       ") is not below the pelvis " + graph.names[mapping.pelvis]);
  return root;
}

// The root's subtree, in depth-first order (parents first); to_rig maps a file joint to
// its place in it (-1: outside).
std::vector<int> subtree_joints(const SkeletonGraph& graph, int root, std::vector<int>& to_rig) {
  std::vector<int> rig_joints = {root};
  to_rig.assign(graph.size(), -1);
  to_rig[root] = 0;
  for (int n = root + 1; n < graph.size(); ++n) {
    const int parent = graph.parents[n];
    if (parent < 0 || to_rig[parent] < 0) continue;
    to_rig[n] = static_cast<int>(rig_joints.size());
    rig_joints.push_back(n);
  }
  return rig_joints;
}

// Joint r of the rig from its scene node: offset and rest rotation relative to its parent
// (in metres), and the joint it moves with (a loose bone's body part, else its parent).
void add_rig_joint(const std::vector<SceneNode>& nodes, const FileSkeleton& file,
                   const HumanoidLayout& mapping, const std::vector<int>& rig_joints,
                   const std::vector<int>& to_rig, size_t r, UserRig& user) {
  const SkeletonGraph& graph = file.graph;
  Rig& rig = user.rig;
  const SceneNode& node = nodes[file.node_of[rig_joints[r]]];
  rig.joint_names.push_back(node.name);
  const bool is_root = r == 0;
  const int parent_joint = graph.parents[rig_joints[r]];
  rig.parents.push_back(is_root ? -1 : to_rig[parent_joint]);
  const SceneNode* parent = is_root ? nullptr : &nodes[file.node_of[parent_joint]];
  rig.offsets.push_back(
      is_root ? Eigen::Vector3f::Zero()
              : Eigen::Vector3f(parent->rotation.conjugate() *
                                ((node.position - parent->position) * user.unit_scale)));
  rig.rest_rotations.push_back(
      is_root ? node.rotation : (parent->rotation.conjugate() * node.rotation).normalized());
  rig.end_sites.push_back(Eigen::Vector3f::Zero());
  const int moves_with = mapping.motion_parents[rig_joints[r]];
  user.motion_parents.push_back(is_root || moves_with < 0 || to_rig[moves_with] < 0
                                    ? rig.parents.back()
                                    : to_rig[moves_with]);
}

}  // namespace

namespace {

// No character rig has this many bones (Mixamo's have 65, a film rig a few thousand): past
// it, the files written would run to gigabytes.
constexpr int kMaxRigJoints = 10000;

// Every node placed where a character can be, in the file's units (centimetre files put a
// person at ~180): a matrix of 1e38 would turn the rig's sizes, and everything written from
// them, into inf and NaN.
void require_plausible_nodes(const SkeletonGraph& graph, const std::string& path) {
  if (graph.size() > kMaxRigJoints)
    throw InputError(path + ": " + std::to_string(graph.size()) +
                     " nodes; reactgan takes rigs of "
                     "up to " +
                     std::to_string(kMaxRigJoints) + " bones");
  for (int i = 0; i < graph.size(); ++i)
    if (!graph.positions[i].allFinite() || graph.positions[i].cwiseAbs().maxCoeff() > 1e7f)
      throw InputError(path + ": node '" + printable(graph.names[i]) +
                       "' lies at NaN, infinity or beyond 10,000 km; its transform is broken");
}

// The rig as built, in metres: finite offsets within 1 km and unit rest rotations.
void require_finite_rig(const UserRig& user, const std::string& path) {
  for (int j = 0; j < user.rig.joint_count(); ++j) {
    const bool offset_ok = user.rig.offsets[j].allFinite() &&
                           user.rig.offsets[j].cwiseAbs().maxCoeff() <= 1e3f &&
                           user.rig.end_sites[j].allFinite();
    const Eigen::Quaternionf q = user.rig.rest_rotation(j);
    if (!offset_ok || !q.coeffs().allFinite() || !(q.norm() > 0.5f && q.norm() < 2.0f))
      throw InputError(path + ": bone '" + printable(user.rig.joint_names[j]) +
                       "' has a broken transform (NaN, infinite, a scale of zero or beyond 1 km)");
  }
  if (!std::isfinite(user.height_m) || !std::isfinite(user.unit_scale))
    throw InputError(path + ": the rig's size is not finite");
}

}  // namespace

UserRig load_user_rig(const std::string& path, const JointMapOverride& overrides) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such rig file");
  const std::string gltf_json = check_rig_file(path);
  const std::vector<SceneNode> nodes = read_scene(path);
  const FileSkeleton file = skeleton_of(nodes);
  const SkeletonGraph& graph = file.graph;
  require_plausible_nodes(graph, path);
  const HumanoidLayout mapping =
      map_rig(graph, path, overrides, declared_joints(declared_humanoid_in_gltf(gltf_json, path)));
  const std::vector<int>& mapped = mapping.sbu_joints;
  std::vector<int> to_rig;
  const std::vector<int> rig_joints =
      subtree_joints(graph, find_rig_root(graph, mapping, path), to_rig);

  UserRig user;
  user.source = path;
  const float torso_height =
      (graph.positions[mapped[sbu::kHead]] - graph.positions[mapping.pelvis]).norm();
  if (torso_height < 1e-6f) throw InputError(path + ": the rig has no height (head on the pelvis)");
  user.unit_scale = metres_per_file_unit(torso_height);
  for (size_t r = 0; r < rig_joints.size(); ++r)
    add_rig_joint(nodes, file, mapping, rig_joints, to_rig, r, user);
  user.pelvis = to_rig[mapping.pelvis];
  user.mapped_by = mapping.mapped_by;
  user.joint_sources = mapping.joint_sources;
  for (int j : mapping.spine) user.spine.push_back(to_rig[j]);
  for (int j : mapping.neck) user.neck.push_back(to_rig[j]);
  user.height_m = mapping.height * user.unit_scale;
  for (size_t r = 0; r < rig_joints.size(); ++r)
    user.loose_bones += user.motion_parents[r] != user.rig.parents[r];
  for (int j = 0; j < sbu::kJointCount; ++j) user.sbu_to_rig.push_back(to_rig[mapped[j]]);
  for (const HumanoidLayout::IkTarget& target : mapping.ik_targets) {
    if (to_rig[target.node] < 0) continue;
    user.ik_targets.push_back({to_rig[target.node], target.moves_with_sbu_joint});
    --user.loose_bones;  // counted above as moving apart from its parent
  }
  require_finite_rig(user, path);
  return user;
}

}  // namespace reactgan
