#pragma once
// What Assimp would otherwise trust in a rig file, checked before it reads it: Assimp builds
// node trees recursively, so a file whose hierarchy is 100,000 nodes deep (a few MB of
// glTF, Collada or BVH) overflows the stack and kills the process; a binary glTF may claim
// gigabytes it does not hold; glTF children may form a cycle. Each check throws InputError
// naming the file and what is wrong.
#include <string>

namespace reactgan {

// Nesting allowed in a rig's hierarchy: real rigs are 10-40 joints deep.
inline constexpr int kMaxRigDepth = 10'000;
// Nodes allowed in an FBX rig (counted before parsing: FBX's hierarchy is in its connections).
inline constexpr long kMaxFbxModels = 200'000;

// Size (at most 512 MB), a binary glTF's declared lengths, and per format the hierarchy's
// depth (glTF/GLB/VRM: nodes' children, no cycles; Collada: element nesting; BVH: braces;
// FBX: the number of Model records). Returns the JSON text of a glTF, GLB or VRM (what the
// file may declare of its humanoid is read from it), empty for other formats.
std::string check_rig_file(const std::string& path);

}  // namespace reactgan
