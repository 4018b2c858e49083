#pragma once
// Distribution metrics on feature vectors (the prototype classifier's penultimate layer, as
// the later systems in this field use them: Action2Motion, ReGenNet, InterGen):
//   Fréchet distance  |mu_r - mu_g|^2 + Tr(S_r + S_g - 2 (S_r S_g)^(1/2))  ("FID")
//   diversity         mean distance between the features of two different samples
//   multimodality     mean distance between two samples for the same input
// Features: one vector per sample, all of one length.
#include <vector>

namespace reactgan {

using FeatureSet = std::vector<std::vector<float>>;

// Covariances are the sample ones (n - 1). Throws std::invalid_argument for sets of
// different widths or with fewer than two vectors.
double frechet_distance(const FeatureSet& real, const FeatureSet& generated);
// Over every pair i < j (0 for fewer than two).
double mean_pairwise_distance(const FeatureSet& features);
// samples_per_input[i]: the features of the samples generated for input i; the mean of
// mean_pairwise_distance over the inputs that have two or more (0 when none has).
double multimodality(const std::vector<FeatureSet>& samples_per_input);

}  // namespace reactgan
