#pragma once
// The paper's stickman as a skinned mesh: a cylinder per bone (bound to the bone's parent
// joint, which rotates it) and a sphere per joint, in the rig's rest pose. Every viewer
// shows it, and Blender builds an armature only from a skinned mesh.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "retarget/rig.h"

namespace reactgan {

struct SkinnedMesh {
  std::vector<Eigen::Vector3f> positions, normals;  // rest (bind) pose, world space
  std::vector<uint16_t> joints;                     // 4 per vertex (index into the rig)
  std::vector<float> weights;                       // 4 per vertex, summing to 1
  std::vector<uint32_t> indices;                    // triangles
};

SkinnedMesh make_stickman(const Rig& rig, float bone_radius = 0.025f, float joint_radius = 0.04f);

}  // namespace reactgan
