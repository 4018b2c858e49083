#include "core/feature_metrics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

namespace reactgan {

namespace {

Eigen::MatrixXd as_matrix(const FeatureSet& features) {  // one sample per row
  const Eigen::Index rows = static_cast<Eigen::Index>(features.size());
  const Eigen::Index columns = features.empty() ? 0 : static_cast<Eigen::Index>(features[0].size());
  Eigen::MatrixXd m(rows, columns);
  for (Eigen::Index i = 0; i < rows; ++i) {
    if (static_cast<Eigen::Index>(features[i].size()) != columns)
      throw std::invalid_argument("feature metrics: vectors of different lengths");
    for (Eigen::Index j = 0; j < columns; ++j) m(i, j) = features[i][j];
  }
  return m;
}

Eigen::MatrixXd covariance(const Eigen::MatrixXd& samples, const Eigen::VectorXd& mean) {
  const Eigen::MatrixXd centred = samples.rowwise() - mean.transpose();
  return centred.transpose() * centred / static_cast<double>(samples.rows() - 1);
}

// The symmetric square root of a positive semi-definite matrix (negative rounding noise
// in its eigenvalues clamped to 0).
Eigen::MatrixXd psd_sqrt(const Eigen::MatrixXd& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(m);
  const Eigen::VectorXd roots = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return solver.eigenvectors() * roots.asDiagonal() * solver.eigenvectors().transpose();
}

}  // namespace

double frechet_distance(const FeatureSet& real, const FeatureSet& generated) {
  if (real.size() < 2 || generated.size() < 2)
    throw std::invalid_argument("frechet_distance: needs two or more vectors in each set");
  const Eigen::MatrixXd r = as_matrix(real), g = as_matrix(generated);
  if (r.cols() != g.cols())
    throw std::invalid_argument("frechet_distance: sets of different widths");
  const Eigen::VectorXd mean_r = r.colwise().mean(), mean_g = g.colwise().mean();
  const Eigen::MatrixXd cov_r = covariance(r, mean_r), cov_g = covariance(g, mean_g);
  // Tr((S_r S_g)^(1/2)) = Tr((S_r^(1/2) S_g S_r^(1/2))^(1/2)): the inner matrix is symmetric
  // positive semi-definite, so its root is well defined even when S_r is singular (fewer
  // samples than features, as on SBU's 35-clip folds).
  const Eigen::MatrixXd root_r = psd_sqrt(cov_r);
  const Eigen::MatrixXd inner = root_r * cov_g * root_r;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(0.5 * (inner + inner.transpose()),
                                                              Eigen::EigenvaluesOnly);
  const double cross = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt().sum();
  // Never below 0 (it is a squared distance): singular covariances leave rounding of 1e-7.
  return std::max(0.0, (mean_r - mean_g).squaredNorm() + cov_r.trace() + cov_g.trace() - 2 * cross);
}

double mean_pairwise_distance(const FeatureSet& features) {
  if (features.size() < 2) return 0;
  const Eigen::MatrixXd m = as_matrix(features);
  double sum = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = i + 1; j < m.rows(); ++j) sum += (m.row(i) - m.row(j)).norm();
  return sum / (static_cast<double>(m.rows()) * (m.rows() - 1) / 2);
}

double multimodality(const std::vector<FeatureSet>& samples_per_input) {
  double sum = 0;
  int inputs = 0;
  for (const FeatureSet& samples : samples_per_input)
    if (samples.size() >= 2) sum += mean_pairwise_distance(samples), ++inputs;
  return inputs ? sum / inputs : 0;
}

}  // namespace reactgan
