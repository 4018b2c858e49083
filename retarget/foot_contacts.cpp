#include "retarget/foot_contacts.h"

#include <Eigen/Geometry>  // unitOrthogonal
#include <algorithm>
#include <stdexcept>

#include "core/skeleton.h"
#include "retarget/internal/statistics.h"
#include "retarget/internal/two_bone_ik.h"

namespace reactgan {

namespace {

using Vec = Eigen::Vector3f;

struct Leg {
  int hip, knee, foot;
};
constexpr Leg kLegs[2] = {{sbu::kLeftHip, sbu::kLeftKnee, sbu::kLeftFoot},
                          {sbu::kRightHip, sbu::kRightKnee, sbu::kRightFoot}};

float bone_length(const Motion& m, int from, int to) {
  std::vector<float> lengths;
  for (int t = 0; t < m.frames; ++t) lengths.push_back((m.at(t, to) - m.at(t, from)).norm());
  return median(lengths);
}

// Drops runs shorter than min_frames.
void keep_long_runs(std::vector<char>& flags, int min_frames) {
  const int n = static_cast<int>(flags.size());
  for (int begin = 0; begin < n;) {
    if (!flags[begin]) {
      ++begin;
      continue;
    }
    int end = begin;
    while (end < n && flags[end]) ++end;
    if (end - begin < min_frames) std::fill(flags.begin() + begin, flags.begin() + end, 0);
    begin = end;
  }
}

// Knee for a hip at `hip` and a foot at `foot`, bending towards where `old_knee` was.
Vec solve_knee(const Vec& hip, const Vec& foot, const Vec& old_knee, float thigh, float shin) {
  return solve_middle_joint(hip, foot, old_knee, thigh, shin);
}

}  // namespace

int FootContacts::planted_frames() const {
  return static_cast<int>(std::count(left.begin(), left.end(), 1) +
                          std::count(right.begin(), right.end(), 1));
}

FootContacts detect_foot_contacts(const Motion& m, const FootContactOptions& options) {
  if (m.joints != sbu::kJointCount)
    throw std::invalid_argument("detect_foot_contacts: expects SBU's 15-joint layout");
  FootContacts contacts;
  contacts.left.assign(m.frames, 0);
  contacts.right.assign(m.frames, 0);
  if (m.frames < 2) return contacts;
  // Ground level: the lower foot, low percentile over the clip (robust to a glitch frame).
  std::vector<float> lowest;
  for (int t = 0; t < m.frames; ++t)
    lowest.push_back(std::min(m.at(t, sbu::kLeftFoot).y(), m.at(t, sbu::kRightFoot).y()));
  std::sort(lowest.begin(), lowest.end());
  const float ground = lowest[lowest.size() / 10];
  for (int side = 0; side < 2; ++side) {
    std::vector<char>& flags = side == 0 ? contacts.left : contacts.right;
    const int foot = kLegs[side].foot;
    for (int t = 0; t < m.frames; ++t) {
      const int before = std::max(t - 1, 0), after = std::min(t + 1, m.frames - 1);
      const float speed =
          (m.at(after, foot) - m.at(before, foot)).norm() * m.fps / (after - before);
      flags[t] =
          speed <= options.max_speed_m_s && m.at(t, foot).y() <= ground + options.max_height_m;
    }
    keep_long_runs(flags, options.min_frames);
  }
  return contacts;
}

Motion pin_foot_contacts(const Motion& m, const FootContacts& contacts, const HipPosition& hip,
                         const LegLengths legs[2], float max_drop_m) {
  if (m.joints != sbu::kJointCount || static_cast<int>(contacts.left.size()) != m.frames ||
      static_cast<int>(contacts.right.size()) != m.frames)
    throw std::invalid_argument("pin_foot_contacts: contacts do not match the motion");
  // Each contact's spot: the median of the foot's positions over the contact.
  std::vector<Vec> planted[2] = {std::vector<Vec>(m.frames), std::vector<Vec>(m.frames)};
  for (int side = 0; side < 2; ++side) {
    const std::vector<char>& flags = side == 0 ? contacts.left : contacts.right;
    for (int begin = 0; begin < m.frames;) {
      if (!flags[begin]) {
        ++begin;
        continue;
      }
      int end = begin;
      while (end < m.frames && flags[end]) ++end;
      Vec spot;
      for (int axis = 0; axis < 3; ++axis) {
        std::vector<float> values;
        for (int t = begin; t < end; ++t) values.push_back(m.at(t, kLegs[side].foot)[axis]);
        spot[axis] = median(values);
      }
      std::fill(planted[side].begin() + begin, planted[side].begin() + end, spot);
      begin = end;
    }
  }
  Motion out = m;
  for (int t = 0; t < m.frames; ++t) {
    const bool on[2] = {contacts.left[t] != 0, contacts.right[t] != 0};
    if (!on[0] && !on[1]) continue;
    // How far the frame must come down for every planted foot to be within reach.
    float drop = 0;
    for (int side = 0; side < 2; ++side) {
      if (!on[side]) continue;
      const Vec v = hip(t, side) - planted[side][t];
      const float reach = 0.999f * (legs[side].thigh + legs[side].shin);
      if (v.norm() <= reach) continue;
      const float across = v.x() * v.x() + v.z() * v.z();
      const float needed =
          across < reach * reach ? v.y() - std::sqrt(reach * reach - across) : max_drop_m;
      drop = std::max(drop, std::min(needed, max_drop_m));
    }
    for (int j = 0; j < m.joints; ++j) out.at(t, j).y() -= drop;
    for (int side = 0; side < 2; ++side) {
      if (!on[side]) continue;
      const Leg leg = kLegs[side];
      const Vec hip_now = hip(t, side) - drop * Vec::UnitY();
      const Vec knee = solve_knee(hip_now, planted[side][t], out.at(t, leg.knee), legs[side].thigh,
                                  legs[side].shin);
      out.at(t, leg.knee) = knee;
      out.at(t, leg.foot) = knee + legs[side].shin * (planted[side][t] - knee).normalized();
    }
  }
  return out;
}

Motion pin_foot_contacts(const Motion& m, const FootContacts& contacts) {
  LegLengths legs[2];
  for (int side = 0; side < 2; ++side)
    legs[side] = {bone_length(m, kLegs[side].hip, kLegs[side].knee),
                  bone_length(m, kLegs[side].knee, kLegs[side].foot)};
  return pin_foot_contacts(
      m, contacts, [&m](int frame, int side) -> Vec { return m.at(frame, kLegs[side].hip); }, legs);
}

}  // namespace reactgan
