#include "core/reaction_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace reactgan {

namespace {

// Positions averaged over a centred window of 2 * radius + 1 frames (shorter at the ends).
Motion smoothed(const Motion& m, int radius) {
  Motion out = m;
  for (int f = 0; f < m.frames; ++f) {
    const int from = std::max(0, f - radius), to = std::min(m.frames - 1, f + radius);
    for (int j = 0; j < m.joints; ++j) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int g = from; g <= to; ++g) sum += m.at(g, j);
      out.at(f, j) = sum / static_cast<float>(to - from + 1);
    }
  }
  return out;
}

// Ranks 1..n of values, ties sharing their mean rank.
std::vector<double> ranks(const std::vector<double>& values) {
  std::vector<size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
  std::vector<double> out(values.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (size_t k = i; k <= j; ++k) out[order[k]] = mean_rank;
    i = j + 1;
  }
  return out;
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

}  // namespace

std::vector<double> displacement_per_frame(const Motion& b) {
  std::vector<double> out(b.frames, 0.0);
  for (int f = 0; f < b.frames; ++f) {
    double sum = 0;
    for (int j = 0; j < b.joints; ++j) sum += (b.at(f, j) - b.at(0, j)).norm();
    out[f] = b.joints > 0 ? sum / b.joints : 0.0;
  }
  return out;
}

ReactionMeasures measure_reaction(const Motion& b) {
  ReactionMeasures out;
  if (b.frames == 0 || b.joints == 0) return out;
  const std::vector<double> displacement = displacement_per_frame(b);
  out.movement_cm =
      100.0 * std::accumulate(displacement.begin(), displacement.end(), 0.0) / b.frames;
  const double peak = *std::max_element(displacement.begin(), displacement.end());
  for (int f = 0; f < b.frames; ++f)
    if (peak > 0 && displacement[f] >= 0.5 * peak) {
      out.onset_frame = f;
      break;
    }
  const Motion smooth = smoothed(b, 2);
  for (int f = 1; f < b.frames; ++f) {
    double sum = 0;
    for (int j = 0; j < b.joints; ++j) sum += (smooth.at(f, j) - smooth.at(f - 1, j)).norm();
    out.peak_speed = std::max(out.peak_speed, sum / b.joints * b.fps);
  }
  return out;
}

double attention_alignment(const std::vector<float>& attention, int frames) {
  if (frames < 3 || attention.size() < static_cast<size_t>(frames) * frames) return 0.0;
  std::vector<double> steps(frames), attended(frames);
  for (int t = 0; t < frames; ++t) {
    const float* row = attention.data() + static_cast<size_t>(t) * frames;
    steps[t] = t;
    attended[t] = static_cast<double>(std::max_element(row, row + frames) - row);
  }
  return pearson(ranks(steps), ranks(attended));
}

}  // namespace reactgan
