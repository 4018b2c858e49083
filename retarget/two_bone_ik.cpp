#include "retarget/internal/two_bone_ik.h"

#include <Eigen/Geometry>  // unitOrthogonal
#include <algorithm>
#include <cmath>

namespace reactgan {

Eigen::Vector3f solve_middle_joint(const Eigen::Vector3f& root, const Eigen::Vector3f& end,
                                   const Eigen::Vector3f& old_middle, float upper, float lower) {
  const Eigen::Vector3f reach = end - root;
  const float distance =
      std::clamp(reach.norm(), std::abs(upper - lower) + 1e-4f, upper + lower - 1e-4f);
  const Eigen::Vector3f along =
      reach.norm() > 1e-6f ? Eigen::Vector3f(reach.normalized()) : Eigen::Vector3f::UnitY();
  Eigen::Vector3f pole = (old_middle - root) - (old_middle - root).dot(along) * along;
  if (pole.norm() < 1e-6f) pole = along.unitOrthogonal();
  pole.normalize();
  const float a = (upper * upper - lower * lower + distance * distance) / (2 * distance);
  const float h = std::sqrt(std::max(upper * upper - a * a, 0.0f));
  return root + a * along + h * pole;
}

}  // namespace reactgan
