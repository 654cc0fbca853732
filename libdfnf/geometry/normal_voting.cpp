#include "geometry/normal_voting.h"

#include <algorithm>
#include <cmath>

#include "core/threads.h"

namespace dfnf {

namespace {

struct Voter {
  Vec3 offset;         // p_j − p
  double spatial;      // the vote's spatial weight (0 beyond R_v)
  double fit_spatial;  // the refit's
  size_t index;
};

struct Vote {
  double score = -1, delta = 0;
  Vec3 normal = Vec3::Zero();
};

struct Kernels {
  double inv_sigma2, inv_tau2;
  double agreement(const Vec3& n, const Vec3& c) const {
    const double cosine = n.dot(c);
    return std::exp(-(1 - cosine * cosine) * inv_sigma2);
  }
  double residual(double r) const { return std::exp(-r * r * inv_tau2); }
};

// S(c) for the plane with normal c (see the header). Each voter's weight and offset are
// computed once and kept for the second sum: this runs for every candidate of every point.
Vote score_candidate(const Vec3& c, const std::vector<Voter>& voters, const Normals& normals, const Kernels& kernels) {
  thread_local std::vector<std::pair<double, double>> terms;  // (weight, offset along c)
  terms.clear();
  double weight_sum = 0, offset_sum = 0;
  for (const Voter& v : voters) {
    if (v.spatial == 0) continue;  // beyond R_v: the refit's only
    const double w = v.spatial * kernels.agreement(normals[v.index], c), offset = c.dot(v.offset);
    terms.emplace_back(w, offset);
    weight_sum += w;
    offset_sum += w * offset;
  }
  Vote vote;
  vote.normal = c;
  if (weight_sum <= 0) return vote;
  vote.delta = offset_sum / weight_sum;
  double score = 0;
  for (const auto& [w, offset] : terms) score += w * kernels.residual(offset - vote.delta);
  vote.score = score * kernels.residual(vote.delta);
  return vote;
}

// Weighted PCA of the winning plane's supporters; c itself when they are too few.
Vec3 refit(const Vote& winner, const std::vector<Voter>& voters, const Normals& normals, const Kernels& kernels) {
  const Vec3& c = winner.normal;
  double total = 0;
  Vec3 centroid = Vec3::Zero();
  std::vector<double> weights(voters.size());
  for (size_t j = 0; j < voters.size(); ++j) {
    weights[j] = voters[j].fit_spatial * kernels.agreement(normals[voters[j].index], c) *
                 kernels.residual(c.dot(voters[j].offset) - winner.delta);
    total += weights[j];
    centroid += weights[j] * voters[j].offset;
  }
  if (total < 3) return c;  // fewer than about three full supporters: no stable plane
  centroid /= total;
  Mat3 covariance = Mat3::Zero();
  for (size_t j = 0; j < voters.size(); ++j) {
    const Vec3 d = voters[j].offset - centroid;
    covariance += weights[j] * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance);
  Vec3 normal = solver.eigenvectors().col(0);
  if (!normal.allFinite() || normal.squaredNorm() == 0) return c;
  normal.normalize();
  return normal.dot(c) < 0 ? Vec3(-normal) : normal;
}

// The winner turned towards the strongest rival face by the hedge share q (see the header).
Vec3 hedge(const Vec3& sharp, const Vote& winner, const std::vector<Vote>& votes, double r_avg, double edge_scale) {
  const Vote* rival = nullptr;
  for (const Vote& vote : votes)
    if (std::abs(vote.normal.dot(winner.normal)) < std::cos(M_PI / 6) && vote.score > 0 &&
        (!rival || vote.score > rival->score))
      rival = &vote;
  if (!rival) return sharp;
  double q = rival->score / (rival->score + winner.score);
  if (edge_scale > 0 && rival->score > 0.05 * winner.score) {
    // p's distance to the line where the two planes meet: the least-norm x with c_w·x = δ_w,
    // c_r·x = δ_r (p is the origin).
    Eigen::Matrix<double, 2, 3> a;
    a.row(0) = winner.normal.transpose();
    a.row(1) = rival->normal.transpose();
    const Eigen::Matrix2d gram = a * a.transpose();
    if (std::abs(gram.determinant()) > 1e-9) {
      const double t = (a.transpose() * gram.inverse() * Eigen::Vector2d(winner.delta, rival->delta)).norm();
      const double s = edge_scale * r_avg;
      q = std::max(q, 0.5 * std::exp(-t * t / (s * s)));
    }
  }
  const Vec3 other = rival->normal.dot(sharp) < 0 ? Vec3(-rival->normal) : rival->normal;
  const Vec3 axis = sharp.cross(other);
  if (axis.norm() < 1e-12) return sharp;
  const double angle = std::acos(std::clamp(sharp.dot(other), -1.0, 1.0));
  return (Eigen::AngleAxisd(q * angle, axis.normalized()) * sharp).normalized();
}

}  // namespace

double estimate_plane_noise(const Points& points, const Normals& normals, const KdTree& tree, double r_avg,
                            const NormalVotingParams& params) {
  if (points.empty()) return 0.0;
  const long n = static_cast<long>(points.size());
  const double radius = params.radius * r_avg, inv_h2 = 1 / (radius * radius);
  std::vector<double> distances(points.size(), 0.0);
#pragma omp parallel num_threads(resolve_threads(params.threads))
  {
    std::vector<Neighbor> ball;
#pragma omp for schedule(dynamic, 256)
    for (long i = 0; i < n; ++i) {
      tree.radius_search(points[i], radius, ball);
      Vec3 centroid = Vec3::Zero();
      double total = 0;
      for (const Neighbor& nb : ball) {
        const double w = std::exp(-nb.second * inv_h2);
        centroid += w * (points[nb.first] - points[i]);
        total += w;
      }
      distances[i] = total > 0 ? std::abs(normals[i].dot(centroid / total)) : 0.0;
    }
  }
  auto middle = distances.begin() + distances.size() / 2;
  std::nth_element(distances.begin(), middle, distances.end());
  return 1.4826 * *middle;
}

void vote_normals(const Points& points, const KdTree& tree, double r_avg, Normals& normals, const std::vector<uint8_t>* mask,
                  const NormalVotingParams& params, Normals* hedged) {
  const long n = static_cast<long>(points.size());
  const double radius = params.radius * r_avg, fit_radius = params.fit_radius * r_avg;
  const double tau = std::max(params.min_tolerance * r_avg,
                              params.tolerance_scale * estimate_plane_noise(points, normals, tree, r_avg, params));
  const Kernels kernels{1 / (params.normal_sigma * params.normal_sigma), 1 / (tau * tau)};
  const Normals input = normals;
  if (hedged) *hedged = normals;
#pragma omp parallel num_threads(resolve_threads(params.threads))
  {
    std::vector<Neighbor> ball;
    std::vector<Voter> voters;
    std::vector<Vote> votes;
#pragma omp for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i) {
      if (mask && !(*mask)[i]) continue;
      tree.radius_search(points[i], std::max(radius, fit_radius), ball);
      voters.clear();
      for (const Neighbor& nb : ball)
        voters.push_back({points[nb.first] - points[i], nb.second < radius * radius ? std::exp(-nb.second / (radius * radius)) : 0.0,
                          std::exp(-nb.second / (fit_radius * fit_radius)), nb.first});
      // Candidates in index order, so that ties resolve the same way on every run.
      std::sort(voters.begin(), voters.end(), [](const Voter& a, const Voter& b) { return a.index < b.index; });
      votes.clear();
      const Vote* winner = nullptr;
      for (const Voter& candidate : voters)
        if (candidate.spatial > 0) votes.push_back(score_candidate(input[candidate.index], voters, input, kernels));
      for (const Vote& vote : votes)
        if (vote.score > 0 && (!winner || vote.score > winner->score)) winner = &vote;
      if (!winner) continue;
      normals[i] = refit(*winner, voters, input, kernels);
      if (hedged) (*hedged)[i] = hedge(normals[i], *winner, votes, r_avg, params.edge_scale);
    }
  }
}

}  // namespace dfnf
