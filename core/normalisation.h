#pragma once
// The paper's pre-processing (section 3): rotate the pair about the vertical axis so that
// A faces +Z at frame 0 and translate so that A's pelvis at frame 0 is the origin. B is
// expressed in the same frame. The inverse returns generated motion to world space.
#include <Eigen/Geometry>
#include <optional>

#include "core/interaction.h"

namespace reactgan {

// normalised = rotation * (world - origin). Computed in double so that a round trip
// through float positions stays within a few float ulps (1e-6 m at SBU's 3 m depths).
struct NormalisingTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // a rotation about +Y
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();        // A's pelvis at frame 0, world

  Eigen::Vector3f apply(const Eigen::Vector3f& world) const {
    return (rotation * (world.cast<double>() - origin)).cast<float>();
  }
  Eigen::Vector3f invert(const Eigen::Vector3f& normalised) const {
    return (rotation.transpose() * normalised.cast<double>() + origin).cast<float>();
  }
  double yaw_radians() const;  // the rotation's angle about +Y
};

// SBU has no pelvis joint: the centre of the two hips stands in for it.
Eigen::Vector3f pelvis(const Motion& motion, int frame);
// The horizontal direction a character faces at a frame, from the hip and shoulder lines
// (left-right across, crossed with up). Unit length; throws InputError when the body is
// degenerate (hips and shoulders collapsed onto a vertical line).
Eigen::Vector3f facing_direction(const Motion& motion, int frame);
// The same, without the throw: nothing for a degenerate or non-finite body (a decoder's
// frame falls back to A's then).
std::optional<Eigen::Vector3f> facing_direction_if_any(const Motion& motion, int frame);

NormalisingTransform normalising_transform(const Motion& a);
Motion apply_transform(const NormalisingTransform& transform, const Motion& world);
Motion invert_transform(const NormalisingTransform& transform, const Motion& normalised);

// Both characters in A's frame; returns the transform used so it can be undone.
NormalisingTransform normalise(Interaction& interaction);

}  // namespace reactgan
