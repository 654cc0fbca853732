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
  double support = 0;  // Σ spatial × normal agreement: how many neighbours share the normal
  double plane_score = -1;  // the score without the plane's distance to p: how well the ball holds the plane
  Vec3 normal = Vec3::Zero();
};

struct Kernels {
  double inv_sigma2, inv_tau2;
  double fit_inv_sigma2;  // the refit's normal agreement, against the refitted normal
  int fit_iterations;
  double min_fit_weight;  // a refit with less total weight keeps the candidate's normal
  double rival_cosine;    // candidates with |n·m| below this are another face
  bool differ(const Vec3& a, const Vec3& b) const { return std::abs(a.dot(b)) < rival_cosine; }
  static double agreement(const Vec3& n, const Vec3& c, double inv) {
    const double cosine = n.dot(c);
    return std::exp(-(1 - cosine * cosine) * inv);
  }
  double agreement(const Vec3& n, const Vec3& c) const { return agreement(n, c, inv_sigma2); }
  double fit_agreement(const Vec3& n, const Vec3& c) const { return agreement(n, c, fit_inv_sigma2); }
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
  vote.support = weight_sum;
  double score = 0;
  for (const auto& [w, offset] : terms) score += w * kernels.residual(offset - vote.delta);
  vote.plane_score = score;
  vote.score = score * kernels.residual(vote.delta);
  return vote;
}

struct Plane {
  Vec3 normal, point;  // the point (relative to p) is the supporters' weighted centroid
};

// One reweighted step of the refit: weighted PCA of the supporters of `current`; `current`
// itself when they are too few.
Plane refit_step(const Plane& current, const std::vector<Voter>& voters, const Normals& normals, const Kernels& kernels) {
  const Vec3& c = current.normal;
  const double delta = c.dot(current.point);
  double total = 0;
  Vec3 centroid = Vec3::Zero();
  thread_local std::vector<double> weights;  // this runs fit_iterations times per refit, per point
  weights.resize(voters.size());
  for (size_t j = 0; j < voters.size(); ++j) {
    weights[j] = voters[j].fit_spatial * kernels.fit_agreement(normals[voters[j].index], c) *
                 kernels.residual(c.dot(voters[j].offset) - delta);
    total += weights[j];
    centroid += weights[j] * voters[j].offset;
  }
  if (total < kernels.min_fit_weight) return {c, total > 0 ? Vec3(centroid / total) : Vec3(delta * c)};  // too few: no stable plane
  centroid /= total;
  Mat3 covariance = Mat3::Zero();
  for (size_t j = 0; j < voters.size(); ++j) {
    const Vec3 d = voters[j].offset - centroid;
    covariance += weights[j] * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance);
  Vec3 normal = solver.eigenvectors().col(0);
  if (!normal.allFinite() || normal.squaredNorm() == 0) return {c, centroid};
  normal.normalize();
  return {normal.dot(c) < 0 ? Vec3(-normal) : normal, centroid};
}

// The candidate's plane refitted by iteratively reweighted PCA (see the header).
Plane refit(const Vote& winner, const std::vector<Voter>& voters, const Normals& normals, const Kernels& kernels) {
  Plane plane{winner.normal, winner.delta * winner.normal};
  for (int step = 0; step < kernels.fit_iterations; ++step) plane = refit_step(plane, voters, normals, kernels);
  return plane;
}

// p's (the origin's) distance to the half of `plane` that holds its point, cut by the line through
// `foot` (the line's point nearest to p) with direction `line`.
double half_plane_distance(const Plane& plane, const Vec3& foot, const Vec3& line) {
  Vec3 across = plane.normal.cross(line);
  if ((plane.point - foot).dot(across) < 0) across = -across;
  const double delta = plane.normal.dot(plane.point);
  return (delta * plane.normal - foot).dot(across) >= 0 ? std::abs(delta) : foot.norm();
}

// Whether the ball holds a second face: a candidate rival_angle or more from the winner whose plane
// scores at least `share` × the winner's, wherever the plane lies. The plane's distance to p is
// left out: it decides which face p is on, not whether the ball holds two. With it, a point of a
// filtered cloud one r_avg from an edge saw no second face (τ is small there) and took the
// non-feature net's normal, rounded by the edge in its patch.
bool has_second_face(const Vote& winner, const std::vector<Vote>& votes, const Kernels& kernels, double share) {
  for (const Vote& vote : votes)
    if (kernels.differ(vote.normal, winner.normal) && vote.plane_score > share * winner.plane_score) return true;
  return false;
}

struct HedgeScales {
  double edge;   // s: the blur of "which face is nearer", in length units
  double stray;  // k: the support a stray normal is discounted by
  double credible_rival;  // a rival whose score is below this × the winner's cannot take p
};

// Which of the two faces holds p, and the hedge between them (see the header). `sharp` becomes
// the rival's plane when the rival's half plane is the nearer; the result is the hedged normal.
Vec3 decide_face(Plane& sharp, const Vote& winner, const std::vector<Vote>& votes, const std::vector<Voter>& voters,
                 const Normals& normals, const Kernels& kernels, const HedgeScales& scales) {
  const Vote* rival = nullptr;
  for (const Vote& vote : votes)
    if (kernels.differ(vote.normal, winner.normal) && vote.score > 0 &&
        (!rival || vote.support > rival->support))
      rival = &vote;
  if (!rival) return sharp.normal;
  Plane other = refit(*rival, voters, normals, kernels);
  const Vec3 axis = sharp.normal.cross(other.normal);
  if (axis.norm() < 1e-6) return sharp.normal;
  const Vec3 line = axis.normalized();
  Eigen::Matrix<double, 2, 3> a;
  a.row(0) = sharp.normal.transpose();
  a.row(1) = other.normal.transpose();
  const Vec3 foot = a.transpose() * (a * a.transpose()).inverse() *
                    Eigen::Vector2d(sharp.normal.dot(sharp.point), other.normal.dot(other.point));
  if (other.normal.dot(sharp.normal) < 0) other.normal = -other.normal;
  const double margin = half_plane_distance(other, foot, line) - half_plane_distance(sharp, foot, line);
  const bool credible = rival->score > scales.credible_rival * winner.score;
  double q = 0.5 * std::erfc(margin / (std::sqrt(2.0) * scales.edge)) * rival->support / (rival->support + scales.stray);
  if (!credible) q = std::min(q, 0.5);
  const bool rival_likelier = q > 0.5;
  const Vec3& from = rival_likelier ? other.normal : sharp.normal;
  const Vec3& to = rival_likelier ? sharp.normal : other.normal;
  const double turn = std::min(q, 1 - q) * std::acos(std::clamp(from.dot(to), -1.0, 1.0));
  const Vec3 hedged = (Eigen::AngleAxisd(turn, from.cross(to).normalized()) * from).normalized();
  if (margin < 0 && credible) sharp = other;
  return hedged;
}

}  // namespace

std::vector<double> plane_noise_distances(const Points& points, const Normals& normals, const KdTree& tree, double r_avg,
                                          const NormalVotingParams& params, const std::vector<size_t>* rows) {
  const long n = static_cast<long>(rows ? rows->size() : points.size());
  const double radius = params.radius * r_avg, inv_h2 = 1 / (radius * radius);
  std::vector<double> distances(static_cast<size_t>(n), 0.0);
#pragma omp parallel num_threads(resolve_threads(params.threads))
  {
    std::vector<Neighbor> ball;
#pragma omp for schedule(dynamic, 256)
    for (long r = 0; r < n; ++r) {
      const size_t i = rows ? (*rows)[static_cast<size_t>(r)] : static_cast<size_t>(r);
      tree.radius_search(points[i], radius, ball);
      Vec3 centroid = Vec3::Zero();
      double total = 0;
      for (const Neighbor& nb : ball) {
        const double w = std::exp(-nb.second * inv_h2);
        centroid += w * (points[nb.first] - points[i]);
        total += w;
      }
      distances[static_cast<size_t>(r)] = total > 0 ? std::abs(normals[i].dot(centroid / total)) : 0.0;
    }
  }
  return distances;
}

double estimate_plane_noise(const Points& points, const Normals& normals, const KdTree& tree, double r_avg,
                            const NormalVotingParams& params, const std::vector<uint8_t>* typical) {
  if (points.empty()) return 0.0;
  std::vector<double> distances = plane_noise_distances(points, normals, tree, r_avg, params, nullptr);
  if (typical) {
    size_t kept = 0;
    for (size_t i = 0; i < distances.size(); ++i)
      if ((*typical)[i]) distances[kept++] = distances[i];
    distances.resize(kept);
    if (distances.empty()) return 0.0;
  }
  auto middle = distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2);
  std::nth_element(distances.begin(), middle, distances.end());
  return kPlaneNoisePerMedian * *middle;
}

void vote_normals(const Points& points, const KdTree& tree, double r_avg, Normals& normals, const std::vector<uint8_t>* typical,
                  const NormalVotingParams& params, Normals* hedged, const Normals* no_rival_normals) {
  const double noise = estimate_plane_noise(points, normals, tree, r_avg, params, typical);
  vote_normals_given_noise(points, tree, r_avg, noise, normals, nullptr, params, hedged, no_rival_normals);
}

void vote_normals_given_noise(const Points& points, const KdTree& tree, double r_avg, double noise, Normals& normals,
                              const std::vector<size_t>* rows, const NormalVotingParams& params, Normals* hedged,
                              const Normals* no_rival_normals) {
  const long n = static_cast<long>(rows ? rows->size() : points.size());
  const double radius = params.radius * r_avg, fit_radius = params.fit_radius * r_avg;
  const double tau = std::max(params.min_tolerance * r_avg, params.tolerance_scale * noise);
  // The spacing within the surface: r_avg less the noise across it (a pair's squared distance
  // gains 2σ² from it), not below r_avg/2. The nearest clean sample is blurred on this scale.
  const double tangential_spacing = std::sqrt(std::max(r_avg * r_avg - 2 * noise * noise, r_avg * r_avg / 4));
  // A cloud without measurable noise is taken as exact samples of the surface: each point is
  // its own nearest sample, so nothing is a gamble.
  const bool hedging = noise > params.exact_noise * r_avg;
  const HedgeScales scales{params.edge_scale * tangential_spacing, params.stray_scale * noise / r_avg, params.credible_rival};
  const Kernels kernels{1 / (params.normal_sigma * params.normal_sigma), 1 / (tau * tau),
                        1 / (params.fit_normal_sigma * params.fit_normal_sigma), std::max(1, params.fit_iterations),
                        params.min_fit_weight, std::cos(params.rival_angle * M_PI / 180)};
  const Normals input = normals;
  if (hedged) *hedged = normals;
#pragma omp parallel num_threads(resolve_threads(params.threads))
  {
    std::vector<Neighbor> ball;
    std::vector<Voter> voters;
    std::vector<Vote> votes;
#pragma omp for schedule(dynamic, 64)
    for (long r = 0; r < n; ++r) {
      const size_t i = rows ? (*rows)[static_cast<size_t>(r)] : static_cast<size_t>(r);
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
      if (no_rival_normals && !has_second_face(*winner, votes, kernels, params.second_face)) {
        normals[i] = (*no_rival_normals)[i];
        if (hedged) (*hedged)[i] = (*no_rival_normals)[i];
        continue;
      }
      Plane sharp = refit(*winner, voters, input, kernels);
      const Vec3 hedged_normal = hedging ? decide_face(sharp, *winner, votes, voters, input, kernels, scales) : sharp.normal;
      normals[i] = sharp.normal;
      if (hedged) (*hedged)[i] = hedged_normal;
    }
  }
}

}  // namespace dfnf
