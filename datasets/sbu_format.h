#pragma once
// SBU Kinect Interaction: class ids, unit conversion and the file layout
// (<set>/<class>/<seq>/skeleton_pos.txt, documented in shared/data/sbu/README.md).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace reactgan::sbu_format {

inline constexpr int kValuesPerLine = 1 + 2 * 15 * 3;  // frame, A's 15 joints, B's 15 joints
// The dataset states no frame rate; the Kinect v1 recorded SBU at 15 fps.
inline constexpr float kDefaultFps = 15.0f;
inline constexpr const char* kSkeletonFile = "skeleton_pos.txt";

// Class ids are SBU's folder numbers: 1 approaching, 2 departing, 3 kicking, 4 pushing,
// 5 shaking hands, 6 hugging, 7 exchanging objects, 8 punching.
std::string class_name(int class_id);
// Accepts the name ("kicking", also "kick") or the folder number ("03", "3"); 0 when unknown.
int class_id_from_name(const std::string& name);
const std::vector<int>& all_class_ids();
// The paper's six classes: kick, push, punch, hug, shake hands, exchange object.
const std::vector<int>& paper_class_ids();

// The file stores x, y in [0,1] and z in [0,7.8125]; README: X = 1280 - 2560x,
// Y = 960 - 1920y, Z = 10000z/7.8125 in millimetres (Y up). These work in metres.
Eigen::Vector3f to_metres(float x, float y, float z);
Eigen::Vector3f from_metres(const Eigen::Vector3f& metres);

// "s01s02" -> {1, 2}; false when the name is not of that form.
bool parse_set_name(const std::string& name, int& subject_a, int& subject_b);
std::string set_name(int subject_a, int subject_b);

}  // namespace reactgan::sbu_format
