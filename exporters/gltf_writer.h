#pragma once
// glTF 2.0 (.glb by default, .gltf on request) through tinygltf: every character under its
// own root node with its own named skin and prefixed joint names, skinned to a stickman,
// and one animation with channels for all of them. Inverse bind matrices are always
// written, sampler inputs carry min/max, quaternions are unit length.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "retarget/rig.h"

namespace reactgan {

struct GltfCharacter {
  std::string name;  // node, skin and joint-name prefix: "A", "B", "ground_truth"
  Rig rig;
  RigAnimation animation;
  Eigen::Vector4f color;  // linear RGBA base colour
};

inline const Eigen::Vector4f kColorA(0.8f, 0.1f, 0.1f, 1.0f);      // red, as in the paper's figures
inline const Eigen::Vector4f kColorB(0.1f, 0.25f, 0.85f, 1.0f);    // blue
inline const Eigen::Vector4f kColorTruth(0.1f, 0.7f, 0.2f, 1.0f);  // green

// binary: GLB; else a .gltf with the buffer embedded as a data URI. Atomic write.
void write_gltf(const std::string& path, const std::vector<GltfCharacter>& characters, bool binary);

}  // namespace reactgan
