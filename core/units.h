#pragma once
// Files that do not say their units (BVH, FBX, many glTF exports) are in metres or in
// centimetres (Mixamo, Unreal, many BVH). One rule decides for every reader: a standing
// character's pelvis-to-head distance is 0.5-0.9 m, so 50-90 means centimetres.
namespace reactgan {

inline constexpr float kCentimetreTorsoThreshold = 5.0f;  // file units, pelvis to head

// Metres per file unit: 0.01 for centimetre files, 1 for metre files.
inline float metres_per_file_unit(float pelvis_to_head_in_file_units) {
  return pelvis_to_head_in_file_units > kCentimetreTorsoThreshold ? 0.01f : 1.0f;
}

}  // namespace reactgan
