#include "core/metrics.h"

#include <stdexcept>

namespace reactgan {

namespace {
void require_same_shape(const Motion& predicted, const Motion& truth) {
  if (predicted.frames != truth.frames || predicted.joints != truth.joints)
    throw std::invalid_argument("metrics: motions differ in frames or joints");
  if (predicted.frames == 0) throw std::invalid_argument("metrics: empty motion");
}
}  // namespace

double average_frame_distance(const Motion& predicted, const Motion& truth) {
  require_same_shape(predicted, truth);
  double sum = 0.0;
  for (int f = 0; f < truth.frames; ++f)
    sum += (predicted.pose(f) - truth.pose(f)).cast<double>().squaredNorm();
  return sum / (static_cast<double>(truth.frames) * truth.joints);
}

double mpjpe_cm(const Motion& predicted, const Motion& truth) {
  require_same_shape(predicted, truth);
  double sum = 0.0;
  for (int f = 0; f < truth.frames; ++f)
    for (int j = 0; j < truth.joints; ++j)
      sum += (predicted.at(f, j) - truth.at(f, j)).cast<double>().norm();
  return 100.0 * sum / (static_cast<double>(truth.frames) * truth.joints);
}

}  // namespace reactgan
