#pragma once
// The nearest-neighbour baseline of the paper's Table 4 (framewise co-occurrence): for each
// frame of A, the training frame whose A pose is nearest (L2 in normalised space); its
// co-occurring B pose is the answer. No temporal model at all.
#include <Eigen/Core>
#include <vector>

#include "core/interaction.h"

namespace reactgan {

class NearestNeighbourBaseline {
 public:
  explicit NearestNeighbourBaseline(const std::vector<const Interaction*>& training);
  Motion react(const Motion& a) const;

 private:
  Eigen::MatrixXf a_poses_;  // [dims, frames] of all training frames
  Eigen::MatrixXf b_poses_;
  Eigen::VectorXf a_norms_;  // squared norms of the columns of a_poses_
  int joints_ = 0;
};

}  // namespace reactgan
