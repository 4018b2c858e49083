#include "core/normalisation.h"

#include <cmath>

#include "core/error.h"
#include "core/skeleton.h"

namespace reactgan {

double NormalisingTransform::yaw_radians() const {
  return std::atan2(rotation(0, 2), rotation(0, 0));
}

Eigen::Vector3f pelvis(const Motion& motion, int frame) {
  return 0.5f * (motion.at(frame, sbu::kLeftHip) + motion.at(frame, sbu::kRightHip));
}

Eigen::Vector3f facing_direction(const Motion& motion, int frame) {
  const std::optional<Eigen::Vector3f> forward = facing_direction_if_any(motion, frame);
  if (!forward)
    throw InputError("cannot tell which way the character faces at frame " + std::to_string(frame) +
                     ": hips and shoulders have no left-right extent");
  return *forward;
}

std::optional<Eigen::Vector3f> facing_direction_if_any(const Motion& motion, int frame) {
  // Hips and shoulders together: either line alone is noisy in Kinect data.
  Eigen::Vector3f across =
      (motion.at(frame, sbu::kLeftHip) - motion.at(frame, sbu::kRightHip)) +
      (motion.at(frame, sbu::kLeftShoulder) - motion.at(frame, sbu::kRightShoulder));
  // Right-handed, +Y up: a character facing +Z has its left at +X, and X x Y = Z.
  Eigen::Vector3f forward = across.cross(Eigen::Vector3f::UnitY());
  forward.y() = 0.0f;
  const float length = forward.norm();
  if (!(length > 1e-6f) || !std::isfinite(length)) return std::nullopt;
  return Eigen::Vector3f(forward / length);
}

NormalisingTransform normalising_transform(const Motion& a) {
  if (a.frames == 0) throw InputError("cannot normalise an empty motion");
  NormalisingTransform transform;
  const Eigen::Vector3f forward = facing_direction(a, 0);
  // Rotating by -phi about Y, with phi the heading of forward, maps forward onto +Z.
  const double phi = std::atan2(double(forward.x()), double(forward.z()));
  transform.rotation = Eigen::AngleAxisd(-phi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  transform.origin = pelvis(a, 0).cast<double>();
  return transform;
}

namespace {
template <typename Fn>
Motion map_points(const Motion& in, Fn&& fn) {
  Motion out(in.frames, in.joints, in.fps);
  for (int f = 0; f < in.frames; ++f)
    for (int j = 0; j < in.joints; ++j) out.at(f, j) = fn(in.at(f, j));
  return out;
}
}  // namespace

Motion apply_transform(const NormalisingTransform& transform, const Motion& world) {
  return map_points(world, [&](const Eigen::Vector3f& p) { return transform.apply(p); });
}

Motion invert_transform(const NormalisingTransform& transform, const Motion& normalised) {
  return map_points(normalised, [&](const Eigen::Vector3f& p) { return transform.invert(p); });
}

NormalisingTransform normalise(Interaction& interaction) {
  const NormalisingTransform transform = normalising_transform(interaction.a);
  interaction.a = apply_transform(transform, interaction.a);
  interaction.b = apply_transform(transform, interaction.b);
  return transform;
}

}  // namespace reactgan
