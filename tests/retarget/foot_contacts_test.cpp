// Foot-contact clean-up: planted feet stay put, legs keep their lengths, steps stay steps.
#include <catch2/catch.hpp>
#include <random>

#include "core/skeleton.h"
#include "retarget/foot_contacts.h"
#include "retarget/humanoid_fit.h"
#include "tests/test_motion.h"

using namespace reactgan;

namespace {
// A figure standing for 10 frames, stepping its left foot forward 30 cm over 6 frames
// (lifted 12 cm), then standing again; Kinect-like 1 cm jitter on every joint.
Motion stepping(uint32_t seed) {
  Motion motion(30, sbu::kJointCount, 15.0f);
  std::mt19937 random(seed);
  std::normal_distribution<float> jitter(0.0f, 0.01f);
  for (int t = 0; t < 30; ++t) {
    place_test_figure(motion, t, Eigen::Vector3f::Zero(), 0.0f);
    const float phase = std::clamp((t - 10) / 6.0f, 0.0f, 1.0f);
    motion.at(t, sbu::kLeftFoot) +=
        Eigen::Vector3f(0, 0.12f * std::sin(phase * M_PI), 0.3f * phase);
    motion.at(t, sbu::kLeftKnee) +=
        Eigen::Vector3f(0, 0.06f * std::sin(phase * M_PI), 0.15f * phase);
    for (int j = 0; j < sbu::kJointCount; ++j)
      motion.at(t, j) += Eigen::Vector3f(jitter(random), jitter(random), jitter(random));
  }
  return motion;
}

// How far the right foot travels while it is planted.
double right_foot_slide(const Motion& m, const FootContacts& contacts) {
  double distance = 0;
  for (int t = 1; t < m.frames; ++t)
    if (contacts.right[t] && contacts.right[t - 1])
      distance += (m.at(t, sbu::kRightFoot) - m.at(t - 1, sbu::kRightFoot)).norm();
  return distance;
}

float leg_length_spread(const Motion& m, int hip, int knee, int foot,
                        const std::vector<char>& frames) {
  float low = 1e9f, high = 0;
  for (int t = 0; t < m.frames; ++t) {
    if (!frames[t]) continue;
    const float thigh = (m.at(t, knee) - m.at(t, hip)).norm();
    const float shin = (m.at(t, foot) - m.at(t, knee)).norm();
    low = std::min(low, thigh + shin);
    high = std::max(high, thigh + shin);
  }
  return high - low;
}
}  // namespace

TEST_CASE("contacts are found while a foot stands, not while it steps", "[retarget][contacts]") {
  const Motion motion = stepping(1);
  const FootContacts contacts = detect_foot_contacts(motion);
  for (int t : {2, 5, 8, 20, 25}) CHECK(contacts.left[t]);
  for (int t = 11; t <= 15; ++t) CHECK_FALSE(contacts.left[t]);  // lifted and moving
  int right = 0;
  for (char planted : contacts.right) right += planted;
  CHECK(right >= 26);  // the right foot never moves (jitter only)
}

TEST_CASE("pinned feet stop sliding and the legs keep their bone lengths", "[retarget][contacts]") {
  const Motion motion = stepping(2);
  const FootContacts contacts = detect_foot_contacts(motion);
  const Motion pinned = pin_foot_contacts(motion, contacts);
  const double slide_before = right_foot_slide(motion, contacts),
               slide_after = right_foot_slide(pinned, contacts);
  INFO("right foot slides " << slide_before << " m before, " << slide_after << " m after");
  CHECK(slide_before > 0.2);
  CHECK(slide_after < 0.01);
  // While planted, thigh + shin is constant to 2 mm after re-solving (jittery before).
  CHECK(leg_length_spread(motion, sbu::kRightHip, sbu::kRightKnee, sbu::kRightFoot,
                          contacts.right) > 0.01f);
  CHECK(leg_length_spread(pinned, sbu::kRightHip, sbu::kRightKnee, sbu::kRightFoot,
                          contacts.right) < 0.002f);
  // The step itself is untouched relative to the body (a frame may come down a little as a
  // whole, for the planted foot to be reached).
  for (int t = 11; t <= 15; ++t) {
    const Eigen::Vector3f before = motion.at(t, sbu::kLeftFoot) - motion.at(t, sbu::kLeftHip);
    const Eigen::Vector3f after = pinned.at(t, sbu::kLeftFoot) - pinned.at(t, sbu::kLeftHip);
    CHECK((after - before).norm() < 1e-6f);
    CHECK(motion.at(t, sbu::kLeftHip).y() - pinned.at(t, sbu::kLeftHip).y() <= 0.05f + 1e-6f);
  }
}

TEST_CASE("with foot contacts on, the rigged feet stay on their spots", "[retarget][contacts]") {
  const Motion motion = stepping(3);
  IkOptions options;
  options.foot_contacts = true;
  const IkResult fit = fit_humanoid(motion, options);
  const FootContacts contacts = detect_foot_contacts(motion);
  CHECK(fit.planted_foot_frames == contacts.planted_frames());
  CHECK(fit.mean_error_m < 0.03);  // against the input as given, jitter included
  const Motion rigged = motion_from_rig(fit), plain = motion_from_rig(fit_humanoid(motion));
  const double slide_plain = right_foot_slide(plain, contacts),
               slide_pinned = right_foot_slide(rigged, contacts);
  INFO("rigged right foot slides " << slide_plain << " m without, " << slide_pinned << " m with");
  CHECK(slide_plain > 0.2);
  CHECK(slide_pinned < 0.01);
}
