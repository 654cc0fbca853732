#pragma once
/// \file
/// Training losses (paper §5 and §6). Both are means over the batch: the paper's sums differ by
/// the constant batch size, which Adam's update is invariant to.
#include <torch/torch.h>

namespace dfnf {

/// L_c = mean_i g(θ_i)·‖γ_i − γ̃_i‖². output, target: B×2; weight: B (g(θ), see
/// ground_truth/point_labels.h).
torch::Tensor weighted_l2_loss(const torch::Tensor& output, const torch::Tensor& target, const torch::Tensor& weight);

/// L_n = mean_i ‖n_i − n̆_i‖². output, target: B×3 or B×6, eigen-space labels with each
/// 3-vector flipped to z ≥ 0 (patch/patch_frame_labels.h).
torch::Tensor normal_l2_loss(const torch::Tensor& output, const torch::Tensor& target);

}  // namespace dfnf
