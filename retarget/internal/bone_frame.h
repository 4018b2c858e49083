#pragma once
// The orthonormal frame IK aims a bone with: x along the bone, y along the part of a twist
// reference (a bend normal, the shoulder line) orthogonal to it, z completing them.
#include <Eigen/Core>

namespace reactgan {

inline Eigen::Matrix3f frame_of(const Eigen::Vector3f& primary, const Eigen::Vector3f& reference) {
  const Eigen::Vector3f x = primary.normalized();
  const Eigen::Vector3f y = (reference - reference.dot(x) * x).normalized();
  Eigen::Matrix3f f;
  f << x, y, x.cross(y);
  return f;
}

}  // namespace reactgan
