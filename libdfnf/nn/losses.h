#pragma once
/// \file
/// Training losses (paper §5 and §6). Both are means over the batch: the paper's sums differ by
/// the constant batch size, which Adam's update is invariant to.
#include <torch/torch.h>

namespace dfnf {

/// L_c = mean_i g(θ_i)·‖γ_i − γ̃_i‖². output, target: B×2; weight: B (g(θ), see
/// ground_truth/point_labels.h).
torch::Tensor weighted_l2_loss(const torch::Tensor& output, const torch::Tensor& target, const torch::Tensor& weight);

/// Beyond the paper: the weighted cross-entropy, mean_i −g(θ_i)·Σ_c γ̃_ic·log(γ_ic + 1e-7)
/// (finite, with a gradient, where γ_ic is 0). output (softmax probabilities), target: B×2;
/// weight: B. Only the classifier reads loss.classifier.
torch::Tensor weighted_cross_entropy_loss(const torch::Tensor& output, const torch::Tensor& target,
                                          const torch::Tensor& weight);

/// L_n = mean_i ‖n_i − n̆_i‖². output, target: B×3 or B×6, eigen-space labels with each
/// 3-vector flipped to z ≥ 0 (patch/patch_frame_labels.h).
torch::Tensor normal_l2_loss(const torch::Tensor& output, const torch::Tensor& target);

/// The permutation-invariant pair loss of the feature net (beyond the paper: the ordered
/// target is ill-posed near an edge, where which face dominates is a coin toss).
/// output: B×7 = (a, b, logit), two unoriented normals and the logit of P(p lies on a's face).
/// target: B×7 = (t1, t2, m), the pair of face normals and m = 1 when p's surface-GT normal is
/// t1 (0 when it is t2). With d(x, y) = min(‖x − y‖², ‖x + y‖²) (sign-invariant; with
/// `sign_invariant` false, d(x, y) = ‖x − y‖² against the labels' z ≥ 0 sign convention):
///   L = min(d(a,t1) + d(b,t2), d(a,t2) + d(b,t1)) + membership_weight · BCE(logit, m'),
/// where m' is m under the matching that attains the minimum, and 1 − m under the other.
torch::Tensor pair_normal_loss(const torch::Tensor& output, const torch::Tensor& target, double membership_weight,
                               bool sign_invariant = true);

/// Per sample: true where the matching (a→t1, b→t2) is the better one, as pair_normal_loss
/// picks it. output, target: B×7 (or B×6).
torch::Tensor pair_matches_in_order(const torch::Tensor& output, const torch::Tensor& target);

}  // namespace dfnf
