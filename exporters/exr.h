#pragma once
// OpenEXR images for game engines and compositors, always float32 (half precision would
// round positions to about 1 mm at 2 m, and attention weights to 3 digits).
// - A joint-animation texture: width = joints, height = frames, R G B = x y z in metres
//   (Y up, the same frame as the glTF files), row 0 = frame 0; the header names the
//   joints (attribute "reactgan:joints", comma separated) and the frame rate
//   ("framesPerSecond", the standard attribute).
// - An attention map: width = A's frames, height = B's frames, one channel Y.
#include <map>
#include <string>
#include <vector>

#include "core/motion.h"

namespace reactgan {

void write_joint_texture_exr(const std::string& path, const Motion& motion,
                             const std::vector<std::string>& joint_names);
// weights[t * frames + s], as write_attention_csv takes them.
void write_attention_exr(const std::string& path, const std::vector<float>& weights, int frames);

// What an EXR file holds, for tests and for users' own tools: float channels by name,
// each width * height values, rows top to bottom.
struct ExrImage {
  int width = 0, height = 0;
  std::map<std::string, std::vector<float>> channels;
  std::map<std::string, std::string> string_attributes;
  double frames_per_second = 0;  // 0 when the file does not state one
};
// Throws InputError naming the file when it is missing or not a readable EXR.
ExrImage read_exr(const std::string& path);
// A joint texture back to a Motion (the inverse of write_joint_texture_exr).
Motion motion_from_joint_texture(const ExrImage& image, const std::string& path);

}  // namespace reactgan
