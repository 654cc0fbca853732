#include "nn/losses.h"

#include "core/error.h"

namespace dfnf {

torch::Tensor weighted_l2_loss(const torch::Tensor& output, const torch::Tensor& target, const torch::Tensor& weight) {
  if (output.sizes() != target.sizes() || output.dim() != 2 || weight.dim() != 1 || weight.size(0) != output.size(0))
    throw Error("weighted_l2_loss: output and target must be B×K and weight B; got " + c10::str(output.sizes()) + ", " +
                c10::str(target.sizes()) + ", " + c10::str(weight.sizes()));
  return (weight * (output - target).pow(2).sum(1)).mean();
}

torch::Tensor weighted_cross_entropy_loss(const torch::Tensor& output, const torch::Tensor& target,
                                          const torch::Tensor& weight) {
  if (output.sizes() != target.sizes() || output.dim() != 2 || weight.dim() != 1 || weight.size(0) != output.size(0))
    throw Error("weighted_cross_entropy_loss: output and target must be B×K and weight B; got " + c10::str(output.sizes()) +
                ", " + c10::str(target.sizes()) + ", " + c10::str(weight.sizes()));
  return -(weight * (target * (output + 1e-7).log()).sum(1)).mean();
}

torch::Tensor normal_l2_loss(const torch::Tensor& output, const torch::Tensor& target) {
  if (output.sizes() != target.sizes() || output.dim() != 2)
    throw Error("normal_l2_loss: output and target must both be B×K; got " + c10::str(output.sizes()) + " and " +
                c10::str(target.sizes()));
  return (output - target).pow(2).sum(1).mean();
}

namespace {

// min(‖x − y‖², ‖x + y‖²) per row of B×3 tensors (‖x − y‖² when not sign-invariant).
torch::Tensor unoriented_squared_distance(const torch::Tensor& x, const torch::Tensor& y, bool sign_invariant) {
  const torch::Tensor same = (x - y).pow(2).sum(1);
  return sign_invariant ? torch::min(same, (x + y).pow(2).sum(1)) : same;
}

struct PairCosts {
  torch::Tensor in_order, swapped;
};

PairCosts pair_costs(const torch::Tensor& output, const torch::Tensor& target, bool sign_invariant) {
  const torch::Tensor a = output.slice(1, 0, 3), b = output.slice(1, 3, 6);
  const torch::Tensor t1 = target.slice(1, 0, 3), t2 = target.slice(1, 3, 6);
  return {unoriented_squared_distance(a, t1, sign_invariant) + unoriented_squared_distance(b, t2, sign_invariant),
          unoriented_squared_distance(a, t2, sign_invariant) + unoriented_squared_distance(b, t1, sign_invariant)};
}

void check_pair_shapes(const char* what, const torch::Tensor& output, const torch::Tensor& target, int64_t columns) {
  if (output.dim() != 2 || target.dim() != 2 || output.size(0) != target.size(0) || output.size(1) < columns ||
      target.size(1) < columns)
    throw Error(std::string(what) + ": output and target must be B×" + std::to_string(columns) + "; got " +
                c10::str(output.sizes()) + " and " + c10::str(target.sizes()));
}

}  // namespace

torch::Tensor pair_normal_loss(const torch::Tensor& output, const torch::Tensor& target, double membership_weight,
                               bool sign_invariant) {
  check_pair_shapes("pair_normal_loss", output, target, 7);
  const PairCosts c = pair_costs(output, target, sign_invariant);
  const torch::Tensor in_order = c.in_order <= c.swapped;
  const torch::Tensor m = target.select(1, 6);
  const torch::Tensor member = torch::where(in_order, m, 1 - m);
  const torch::Tensor bce = torch::binary_cross_entropy_with_logits(output.select(1, 6), member.detach());
  return torch::min(c.in_order, c.swapped).mean() + membership_weight * bce;
}

torch::Tensor pair_matches_in_order(const torch::Tensor& output, const torch::Tensor& target) {
  check_pair_shapes("pair_matches_in_order", output, target, 6);
  const PairCosts c = pair_costs(output, target, true);
  return c.in_order <= c.swapped;
}

}  // namespace dfnf
