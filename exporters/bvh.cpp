#include "exporters/bvh.h"

#include <cerrno>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace reactgan {

namespace {

constexpr float kDegrees = 57.29577951308232f;

float unwrap(float angle, float previous) {
  while (angle - previous > 180.0f) angle -= 360.0f;
  while (angle - previous < -180.0f) angle += 360.0f;
  return angle;
}

void write_joint(const Rig& rig, const RigAnimation& animation, int joint, int depth,
                 std::string& out, std::vector<int>& order) {
  const std::string indent(2 * depth, ' ');
  char line[256];
  const bool root = rig.parents[joint] < 0;
  out += indent + (root ? "ROOT " : "JOINT ") + rig.joint_names[joint] + "\n" + indent + "{\n";
  const Eigen::Vector3f offset =
      root ? Eigen::Vector3f::Zero() : rig.offsets[joint];  // Blender: root is absolute
  std::snprintf(line, sizeof line, "%s  OFFSET %.6f %.6f %.6f\n", indent.c_str(), offset.x(),
                offset.y(), offset.z());
  out += line;
  // Joints that move apart from their parent (a deform-only rig's loose bones) carry
  // position channels as the root does.
  const bool positioned = root || animation.moves_apart(rig, joint);
  out += indent +
         (positioned ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                     : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
  order.push_back(joint);
  const std::vector<int> children = rig.children(joint);
  for (int child : children) write_joint(rig, animation, child, depth + 1, out, order);
  if (children.empty()) {
    Eigen::Vector3f end = rig.end_sites[joint];
    if (end.isZero())
      end = Eigen::Vector3f(0.0f, 0.05f, 0.0f);  // End Site offsets must not be zero
    std::snprintf(line, sizeof line, "%s  End Site\n%s  {\n%s    OFFSET %.6f %.6f %.6f\n%s  }\n",
                  indent.c_str(), indent.c_str(), indent.c_str(), end.x(), end.y(), end.z(),
                  indent.c_str());
    out += line;
  }
  out += indent + "}\n";
}

struct Tokens {
  std::vector<std::pair<std::string, long>> items;  // token, line
  size_t next = 0;
  std::string path;
  const std::string& peek() const {
    static const std::string none;
    return next < items.size() ? items[next].first : none;
  }
  long line() const {
    return next < items.size() ? items[next].second : (items.empty() ? 0 : items.back().second);
  }
  std::string take() {
    if (next >= items.size()) throw InputError(at_place(path, line(), "the file ends early"));
    return items[next++].first;
  }
  void expect(const std::string& word) {
    const long where = line();
    const std::string got = take();
    if (got != word)
      throw InputError(
          at_place(path, where, "expected '" + word + "', found '" + printable(got) + "'"));
  }
  float number() {
    const long where = line();
    const std::string text = take();
    char* end = nullptr;
    const float value = std::strtof(text.c_str(), &end);
    // Past 1e6 (cm or degrees) a unit conversion or a rotation could overflow to inf.
    if (end == text.c_str() || *end != '\0' || !std::isfinite(value) || std::abs(value) > 1e6f)
      throw InputError(
          at_place(path, where, "'" + printable(text) + "' is not a number from -1e6 to 1e6"));
    return value;
  }
  // A whole number in [low, high]: "2.9" or "1e12" is an error, never a truncation.
  long integer(long low, long high, const char* what) {
    const long where = line();
    const std::string text = take();
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE || value < low || value > high)
      throw InputError(at_place(path, where,
                                std::string(what) + " must be a whole number from " +
                                    std::to_string(low) + " to " + std::to_string(high) +
                                    ", found '" + printable(text) + "'"));
    return static_cast<long>(value);
  }
  size_t remaining() const { return items.size() - next; }
};

// Limits checked before anything is allocated from what a file claims: generous for real
// capture (two hours at 120 fps is 864,000 frames), and far below what would exhaust
// memory or the stack.
constexpr long kMaxFrames = 2'000'000;
constexpr int kMaxJoints = 10'000;
constexpr int kMaxDepth = 256;

struct Channels {
  int position_axes[3] = {-1, -1, -1};  // index within the joint's channels, per axis
  std::vector<int> rotation_axes;       // axis (0 x, 1 y, 2 z) of each rotation channel, in order
  std::vector<int> kinds;               // per channel: 0-2 position x/y/z, 3-5 rotation x/y/z
};

void parse_joint(Tokens& t, BvhFile& bvh, std::vector<Channels>& channels, int parent, int depth) {
  const int joint = bvh.rig.joint_count();
  if (depth > kMaxDepth)
    throw InputError(at_place(
        t.path, t.line(), "the hierarchy is deeper than " + std::to_string(kMaxDepth) + " joints"));
  if (joint >= kMaxJoints)
    throw InputError(
        at_place(t.path, t.line(), "more than " + std::to_string(kMaxJoints) + " joints"));
  bvh.rig.joint_names.push_back(t.take());
  bvh.rig.parents.push_back(parent);
  bvh.rig.end_sites.push_back(Eigen::Vector3f::Zero());
  t.expect("{");
  t.expect("OFFSET");
  const float x = t.number(), y = t.number(), z = t.number();
  bvh.rig.offsets.emplace_back(x, y, z);
  Channels c;
  if (t.peek() == "CHANNELS") {
    t.take();
    const int count = static_cast<int>(t.integer(0, 6, "the CHANNELS count"));
    for (int i = 0; i < count; ++i) {
      const long at = t.line();
      const std::string name = t.take();
      static const char* kNames[] = {"Xposition", "Yposition", "Zposition",
                                     "Xrotation", "Yrotation", "Zrotation"};
      int kind = -1;
      for (int k = 0; k < 6; ++k)
        if (name == kNames[k]) kind = k;
      if (kind < 0)
        throw InputError(at_place(t.path, at, "unknown channel '" + printable(name) + "'"));
      c.kinds.push_back(kind);
    }
  }
  channels.push_back(c);
  while (t.peek() != "}") {
    const long where = t.line();
    const std::string word = t.take();
    if (word == "JOINT") {
      parse_joint(t, bvh, channels, joint, depth + 1);
    } else if (word == "End") {
      t.expect("Site");
      t.expect("{");
      t.expect("OFFSET");
      const float ex = t.number(), ey = t.number(), ez = t.number();
      bvh.rig.end_sites[joint] = Eigen::Vector3f(ex, ey, ez);
      t.expect("}");
    } else {
      throw InputError(at_place(
          t.path, where, "expected JOINT, End Site or '}', found '" + printable(word) + "'"));
    }
  }
  t.expect("}");
}

}  // namespace

Eigen::Vector3f zxy_degrees(const Eigen::Quaternionf& rotation, const Eigen::Vector3f& previous) {
  const Eigen::Matrix3f r = rotation.normalized().toRotationMatrix();
  const float x = std::asin(std::clamp(r(2, 1), -1.0f, 1.0f));
  const float y = std::atan2(-r(2, 0), r(2, 2));
  const float z = std::atan2(-r(0, 1), r(1, 1));
  return {unwrap(z * kDegrees, previous.x()), x * kDegrees, unwrap(y * kDegrees, previous.z())};
}

std::string format_bvh(const Rig& rig, const RigAnimation& animation) {
  std::string out = "HIERARCHY\n";
  std::vector<int> order;  // the depth-first order MOTION follows
  for (int j = 0; j < rig.joint_count(); ++j)
    if (rig.parents[j] < 0) {
      write_joint(rig, animation, j, 0, out, order);
      break;  // one root per file
    }
  char line[128];
  std::snprintf(line, sizeof line, "MOTION\nFrames: %d\nFrame Time: %.8f\n", animation.frames,
                1.0 / animation.fps);
  out += line;
  std::vector<Eigen::Vector3f> previous(rig.joint_count(), Eigen::Vector3f::Zero());
  std::vector<char> moves(rig.joint_count());
  for (int j = 0; j < rig.joint_count(); ++j) moves[j] = animation.moves_apart(rig, j);
  for (int f = 0; f < animation.frames; ++f) {
    std::string row;
    for (int joint : order) {
      if (rig.parents[joint] < 0 || moves[joint]) {
        const Eigen::Vector3f p =
            rig.parents[joint] < 0
                ? Eigen::Vector3f(animation.root_translation[f] + rig.offsets[joint])
                : animation.translations[f][joint];
        std::snprintf(line, sizeof line, "%.6f %.6f %.6f ", p.x(), p.y(), p.z());
        row += line;
      }
      const Eigen::Vector3f zxy = zxy_degrees(animation.rotations[f][joint], previous[joint]);
      previous[joint] = zxy;
      std::snprintf(line, sizeof line, "%.6f %.6f %.6f ", zxy.x(), zxy.y(), zxy.z());
      row += line;
    }
    row.back() = '\n';
    out += row;
  }
  return out;
}

void write_bvh(const std::string& path, const Rig& rig, const RigAnimation& animation) {
  write_file_atomically(path, format_bvh(rig, animation));
}

namespace {

// The file's words, each with its line ("Frame Time:" and "Frames:" keep their colon).
Tokens tokenize(const std::string& text, const std::string& path) {
  Tokens t;
  t.path = path;
  std::istringstream lines(text);
  std::string line_text;
  long line_number = 0;
  while (std::getline(lines, line_text)) {
    ++line_number;
    std::istringstream words(line_text);
    std::string word;
    while (words >> word) t.items.emplace_back(word, line_number);
  }
  return t;
}

// MOTION's header: the frame count and the frame time, checked against what follows.
void parse_motion_header(Tokens& t, const std::vector<Channels>& channels, BvhFile& bvh) {
  t.expect("MOTION");
  t.expect("Frames:");
  const long frames_line = t.line();
  const long frames = t.integer(1, kMaxFrames, "Frames");
  t.expect("Frame");
  t.expect("Time:");
  const long time_line = t.line();
  const float frame_time = t.number();
  // 0.1 ms to 10 s a frame: a denormal or huge Frame Time would make the rate inf or 0.
  if (!(frame_time >= 1e-4f && frame_time <= 10.0f))
    throw InputError(at_place(t.path, time_line, "Frame Time must be from 0.0001 to 10 seconds"));
  size_t values_per_frame = 0;
  for (const Channels& c : channels) values_per_frame += c.kinds.size();
  // The values must be there before frames are allocated for them, and no more than that.
  const size_t needed = values_per_frame * static_cast<size_t>(frames);
  if (t.remaining() != needed)
    throw InputError(at_place(t.path, frames_line,
                              "Frames says " + std::to_string(frames) + " frames of " +
                                  std::to_string(values_per_frame) + " values (" +
                                  std::to_string(needed) + "), but the file has " +
                                  std::to_string(t.remaining()) + " values after it"));
  bvh.animation.fps = 1.0f / frame_time;
  bvh.animation.frames = static_cast<int>(frames);
}

// One frame's values, joint by joint in file (depth-first) order.
void parse_frame(Tokens& t, const std::vector<Channels>& channels, bool joints_move, BvhFile& bvh) {
  const int joints = bvh.rig.joint_count();
  Eigen::Vector3f root = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> translations;
  std::vector<Eigen::Quaternionf> rotations(joints, Eigen::Quaternionf::Identity());
  for (int j = 0; j < joints; ++j) {
    Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
    Eigen::Vector3f position = bvh.rig.offsets[j];
    bool has_position = false;
    for (int kind : channels[j].kinds) {
      const float value = t.number();
      if (kind < 3) {
        position[kind] = value;
        has_position = true;
      } else {
        const Eigen::Vector3f axis = Eigen::Vector3f::Unit(kind - 3);
        q = q * Eigen::Quaternionf(Eigen::AngleAxisf(value / kDegrees, axis));
      }
    }
    rotations[j] = q.normalized();
    // The root's position channels are absolute (Blender's reading), so FK puts it there.
    if (bvh.rig.parents[j] < 0 && has_position) root = position - bvh.rig.offsets[j];
    if (joints_move) translations.push_back(bvh.rig.parents[j] < 0 ? bvh.rig.offsets[j] : position);
  }
  if (joints_move) bvh.animation.translations.push_back(std::move(translations));
  bvh.animation.root_translation.push_back(root);
  bvh.animation.rotations.push_back(rotations);
}

}  // namespace

BvhFile parse_bvh(const std::string& text, const std::string& path) {
  Tokens t = tokenize(text, path);
  BvhFile bvh;
  std::vector<Channels> channels;
  t.expect("HIERARCHY");
  t.expect("ROOT");
  parse_joint(t, bvh, channels, -1, 0);
  parse_motion_header(t, channels, bvh);
  // Position channels below the root move that joint from its parent (the translations).
  bool joints_move = false;
  for (int j = 1; j < bvh.rig.joint_count(); ++j)
    for (int kind : channels[j].kinds) joints_move |= kind < 3;
  for (int f = 0; f < bvh.animation.frames; ++f) parse_frame(t, channels, joints_move, bvh);
  return bvh;
}

BvhFile read_bvh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(at_place(path, 0, "no such file"));
  std::stringstream text;
  text << in.rdbuf();
  return parse_bvh(text.str(), path);
}

}  // namespace reactgan
