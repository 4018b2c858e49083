#include "model/train/nearest_neighbour.h"

#include <stdexcept>

namespace reactgan {

NearestNeighbourBaseline::NearestNeighbourBaseline(
    const std::vector<const Interaction*>& training) {
  long frames = 0;
  for (const Interaction* interaction : training) frames += interaction->a.frames;
  if (frames == 0) throw std::invalid_argument("nearest neighbour: no training frames");
  joints_ = training.front()->a.joints;
  const int dims = joints_ * 3;
  a_poses_.resize(dims, frames);
  b_poses_.resize(dims, frames);
  long column = 0;
  for (const Interaction* interaction : training)
    for (int f = 0; f < interaction->a.frames; ++f, ++column) {
      a_poses_.col(column) = interaction->a.pose(f);
      b_poses_.col(column) = interaction->b.pose(f);
    }
  a_norms_ = a_poses_.colwise().squaredNorm().transpose();
}

Motion NearestNeighbourBaseline::react(const Motion& a) const {
  Eigen::MatrixXf query(joints_ * 3, a.frames);
  for (int f = 0; f < a.frames; ++f) query.col(f) = a.pose(f);
  // |t - q|^2 = |t|^2 - 2 t.q + |q|^2; |q|^2 does not change the argmin.
  const Eigen::MatrixXf scores = (-2.0f * (a_poses_.transpose() * query)).colwise() + a_norms_;
  Motion b(a.frames, joints_, a.fps);
  for (int f = 0; f < a.frames; ++f) {
    Eigen::Index best = 0;
    scores.col(f).minCoeff(&best);
    Eigen::Map<Eigen::VectorXf>(&b.positions[static_cast<size_t>(f) * joints_ * 3], joints_ * 3) =
        b_poses_.col(best);
  }
  return b;
}

}  // namespace reactgan
