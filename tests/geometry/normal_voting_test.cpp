#include "geometry/normal_voting.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace dfnf;

namespace {

double angle_deg(const Vec3& a, const Vec3& b) { return std::acos(std::min(1.0, std::abs(a.dot(b)))) * 180 / M_PI; }

// The surface of the cube [-1, 1]³ on a grid of spacing h, each point with its face normal;
// points on an edge or a corner (on two faces at once) are flagged, as no face is theirs.
struct GridCube {
  Points points;
  Normals normals;
  std::vector<uint8_t> on_edge;
  double spacing;
  explicit GridCube(int cells = 24) : spacing(2.0 / cells) {
    for (int axis = 0; axis < 3; ++axis)
      for (const double side : {-1.0, 1.0})
        for (int i = 0; i <= cells; ++i)
          for (int j = 0; j <= cells; ++j) {
            Vec3 p;
            p[axis] = side;
            p[(axis + 1) % 3] = -1 + i * spacing;
            p[(axis + 2) % 3] = -1 + j * spacing;
            const bool edge = i == 0 || j == 0 || i == cells || j == cells;
            if (edge && axis > 0) continue;  // each edge point once
            points.push_back(p);
            normals.push_back(Vec3::Unit(axis));
            on_edge.push_back(edge);
          }
  }
  // The face normal of a point not on an edge: the axis where |p| reaches 1.
  Vec3 face_normal(const Vec3& p) const {
    int axis = 0;
    p.cwiseAbs().maxCoeff(&axis);
    return Vec3::Unit(axis);
  }
};

// `points` with isotropic Gaussian noise of standard deviation `sigma`.
Points jittered(const Points& points, double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> gaussian(0, sigma);
  Points noisy = points;
  for (Vec3& p : noisy) p += Vec3(gaussian(rng), gaussian(rng), gaussian(rng));
  return noisy;
}

// The share of off-edge points whose normal is within `tolerance` degrees of their face's.
double share_right(const GridCube& cube, const Points& points, const Normals& normals, double tolerance) {
  size_t right = 0, counted = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (cube.on_edge[i]) continue;
    ++counted;
    if (angle_deg(normals[i], cube.face_normal(cube.points[i])) < tolerance) ++right;
  }
  return static_cast<double>(right) / counted;
}

}  // namespace

TEST_CASE("voting keeps the exact normals of a noise-free cube", "[geometry]") {
  const GridCube cube;
  const KdTree tree(cube.points);
  Normals normals = cube.normals;
  vote_normals(cube.points, tree, cube.spacing, normals);
  CHECK(share_right(cube, cube.points, normals, 0.5) == 1.0);
}

TEST_CASE("voting corrects the wrong face near edges and lone wrong normals", "[geometry]") {
  const GridCube cube;
  const KdTree tree(cube.points);
  Normals normals = cube.normals;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> gaussian(0, 1);
  size_t damaged = 0;
  for (size_t i = 0; i < normals.size(); ++i) {
    if (cube.on_edge[i]) continue;
    const Vec3& p = cube.points[i];
    const Vec3 face = cube.face_normal(p);
    // Within 1.5 spacings of an edge, a third take the neighbouring face's normal.
    int other = -1;
    for (int axis = 0; axis < 3; ++axis)
      if (face[axis] == 0 && std::abs(p[axis]) > 1 - 1.5 * cube.spacing) other = axis;
    if (other >= 0 && uniform(rng) < 1.0 / 3) {
      normals[i] = Vec3::Unit(other);
      ++damaged;
    } else if (uniform(rng) < 0.05) {
      normals[i] = Vec3(gaussian(rng), gaussian(rng), gaussian(rng)).normalized();
      ++damaged;
    }
  }
  REQUIRE(damaged > 150);
  REQUIRE(share_right(cube, cube.points, normals, 2.0) < 0.92);
  vote_normals(cube.points, tree, cube.spacing, normals);
  CHECK(share_right(cube, cube.points, normals, 2.0) > 0.99);
}

TEST_CASE("voting on a noisy cube keeps the faces apart and smooths the normals", "[geometry]") {
  const GridCube cube;
  std::mt19937_64 rng(11);
  const Points noisy = jittered(cube.points, 0.25 * cube.spacing, rng);
  const KdTree tree(noisy);
  // Start from the exact normals with 15° of random tilt.
  Normals normals = cube.normals;
  std::normal_distribution<double> tilt(0, 15 * M_PI / 180 / std::sqrt(2.0));
  for (Vec3& n : normals) {
    const Vec3 axis = n.unitOrthogonal();
    n = Eigen::AngleAxisd(tilt(rng), axis) * Eigen::AngleAxisd(tilt(rng), n.cross(axis)) * n;
  }
  const double before = share_right(cube, noisy, normals, 10.0);
  vote_normals(noisy, tree, cube.spacing, normals);
  const double after = share_right(cube, noisy, normals, 10.0);
  CHECK(after > before + 0.2);
  CHECK(after > 0.9);
  // Within 1.5 spacings of an edge, points still take a face, not a blend of the two.
  size_t blended = 0, near_edge = 0;
  for (size_t i = 0; i < noisy.size(); ++i) {
    if (cube.on_edge[i]) continue;
    const Vec3 face = cube.face_normal(cube.points[i]);
    if ((cube.points[i].cwiseAbs().array() > 1 - 1.5 * cube.spacing).count() < 2) continue;
    ++near_edge;
    if (std::abs(normals[i].dot(face)) < std::cos(30 * M_PI / 180)) ++blended;
  }
  REQUIRE(near_edge > 100);
  CHECK(blended < near_edge / 10);
}

TEST_CASE("the noise scale of a noisy plane is its noise", "[geometry]") {
  std::mt19937_64 rng(3);
  const double sigma = 0.02;
  std::normal_distribution<double> gaussian(0, sigma);
  Points points;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) points.emplace_back(i * 0.05, j * 0.05, gaussian(rng));
  const Normals normals(points.size(), Vec3::UnitZ());
  const KdTree tree(points);
  const double estimate = estimate_plane_noise(points, normals, tree, 0.05);
  CHECK(estimate == Approx(sigma).epsilon(0.25));
}

TEST_CASE("hedged normals lean towards the other face only next to an edge, and only under noise", "[geometry]") {
  const GridCube cube;
  // The distance from an off-edge grid point to its nearest edge, in spacings, and that edge's
  // other face.
  auto nearest_edge = [&](const Vec3& p, Vec3& other) {
    const Vec3 face = cube.face_normal(p);
    double nearest = 1e9;
    for (int axis = 0; axis < 3; ++axis)
      if (face[axis] == 0 && (1 - std::abs(p[axis])) / cube.spacing < nearest) {
        nearest = (1 - std::abs(p[axis])) / cube.spacing;
        other = Vec3::Unit(axis);
      }
    return nearest;
  };
  {  // Noise-free: every point is where its sample is, nothing is ambiguous, nothing is hedged.
    const KdTree tree(cube.points);
    Normals sharp = cube.normals, hedged;
    vote_normals(cube.points, tree, cube.spacing, sharp, nullptr, {}, &hedged);
    for (size_t i = 0; i < cube.points.size(); ++i)
      if (!cube.on_edge[i]) CHECK(angle_deg(hedged[i], cube.face_normal(cube.points[i])) < 0.5);
  }
  // Noise of a quarter spacing: within a spacing of an edge the face is a gamble, and the
  // hedged normal turns about the edge towards the other face; far from edges it stays.
  std::mt19937_64 rng(5);
  const Points noisy = jittered(cube.points, 0.25 * cube.spacing, rng);
  const KdTree tree(noisy);
  Normals sharp = cube.normals, hedged;
  vote_normals(noisy, tree, cube.spacing, sharp, nullptr, {}, &hedged);
  double near_lean = 0, far_lean = 0;
  size_t near_count = 0, far_count = 0, off_axis = 0, past_bisector = 0;
  for (size_t i = 0; i < noisy.size(); ++i) {
    if (cube.on_edge[i]) continue;
    Vec3 other;
    const double distance = nearest_edge(cube.points[i], other);
    const Vec3 face = cube.face_normal(cube.points[i]);
    const double lean = angle_deg(hedged[i], face);
    if (distance > 3.5) {
      far_lean += lean;
      ++far_count;
    } else if (distance < 1.5) {
      near_lean += lean;
      ++near_count;
      if (lean > 46.0) ++past_bisector;  // the sharp normal itself took the other face
      if (std::abs(hedged[i].dot(face.cross(other))) > std::sin(10 * M_PI / 180)) ++off_axis;
    }
  }
  REQUIRE(near_count > 100);
  REQUIRE(far_count > 1000);
  CHECK(near_lean / near_count > 3 * (far_lean / far_count));
  CHECK(far_lean / far_count < 5.0);
  CHECK(off_axis < near_count / 10);
  CHECK(past_bisector < near_count / 50);  // the lean is about the edge, towards the other face
}

TEST_CASE("a few stray normals on a noisy face do not turn their neighbours' hedged normals", "[geometry]") {
  const GridCube cube;
  std::mt19937_64 rng(11);
  const Points noisy = jittered(cube.points, 0.25 * cube.spacing, rng);
  // One point in fifty, away from the edges, gets a normal 45° off its face: what a network
  // gives on a bad patch. Each stray is a rival plane of one supporter.
  Normals sharp = cube.normals;
  std::vector<uint8_t> stray(noisy.size(), 0);
  auto far_from_edges = [&](const Vec3& p) {
    Vec3 a = p.cwiseAbs();
    std::sort(a.data(), a.data() + 3);
    return a[1] < 1 - 4 * cube.spacing;  // the two in-face coordinates at least 4 spacings in
  };
  for (size_t i = 0; i < noisy.size(); i += 50)
    if (!cube.on_edge[i] && far_from_edges(cube.points[i])) {
      const Vec3 face = cube.face_normal(cube.points[i]);
      const Vec3 along = face.unitOrthogonal();
      sharp[i] = (face + along).normalized();
      stray[i] = 1;
    }
  const KdTree tree(noisy);
  Normals hedged;
  vote_normals(noisy, tree, cube.spacing, sharp, nullptr, {}, &hedged);
  double lean = 0, worst = 0;
  size_t count = 0;
  for (size_t i = 0; i < noisy.size(); ++i) {
    if (stray[i] || cube.on_edge[i] || !far_from_edges(cube.points[i])) continue;
    const double a = angle_deg(hedged[i], cube.face_normal(cube.points[i]));
    lean += a;
    worst = std::max(worst, a);
    ++count;
  }
  REQUIRE(count > 1000);
  INFO("mean lean " << lean / count << "°, worst " << worst << "°");
  // A stray is discounted, not ignored: it is one supporter against k = stray_scale·σ̂/r_avg
  // (0.5 here), so a neighbour that lies on its plane may lean by up to about a third of the
  // 45° (16° measured, 2.2° on average over the face, noise included).
  CHECK(lean / count < 3.0);
  CHECK(worst < 20.0);
  size_t strays_fixed = 0, strays = 0;
  for (size_t i = 0; i < noisy.size(); ++i)
    if (stray[i]) {
      ++strays;
      strays_fixed += angle_deg(sharp[i], cube.face_normal(cube.points[i])) < 5.0;
    }
  CHECK(strays_fixed == strays);  // and the strays themselves take their face's normal
}

TEST_CASE("next to an edge the sharp normal is the face nearer to the point, not the one with more of its ball",
          "[geometry]") {
  const GridCube cube;
  std::mt19937_64 rng(13);
  // Noise of 0.6 spacings, about what a 1 % training cloud has (σ̂ ≈ 0.5 r_avg): the noise
  // carries some points over to the other face's side of an edge.
  const Points noisy = jittered(cube.points, 0.6 * cube.spacing, rng);
  // The distance from p to the square face of the cube [-1, 1]³ on `axis`, on p's side.
  auto face_distance = [](const Vec3& p, int axis) {
    Vec3 nearest = p.cwiseMax(Vec3::Constant(-1)).cwiseMin(Vec3::Constant(1));
    nearest[axis] = p[axis] < 0 ? -1.0 : 1.0;
    return (p - nearest).norm();
  };
  const KdTree tree(noisy);
  Normals sharp = cube.normals;
  vote_normals(noisy, tree, cube.spacing, sharp);
  size_t near_edge = 0, nearer_face = 0;
  for (size_t i = 0; i < noisy.size(); ++i) {
    const Vec3 a = cube.points[i].cwiseAbs();
    if ((a.array() > 1 - 2.5 * cube.spacing).count() != 2) continue;  // within 2.5 spacings of one edge
    int best_axis = 0;
    double best = 1e9, second = 1e9;
    for (int axis = 0; axis < 3; ++axis) {
      const double d = face_distance(noisy[i], axis);
      if (d < best) {
        second = best;
        best = d;
        best_axis = axis;
      } else {
        second = std::min(second, d);
      }
    }
    if (second - best < 0.1 * cube.spacing) continue;  // too close to call
    ++near_edge;
    nearer_face += angle_deg(sharp[i], Vec3::Unit(best_axis)) < 10.0;
  }
  REQUIRE(near_edge > 500);
  INFO(nearer_face << " of " << near_edge << " points next to an edge take the nearer face");
  // Measured: 881 of 927. Taking the face with the higher vote, as before 2026-12-14, gave 857
  // (the points that the noise carried over keep the face of their sample, which holds more of
  // their ball).
  CHECK(nearer_face > 0.93 * near_edge);
}



// A fallback told apart from any vote: each face normal turned by 20°.
Normals turned_by_20_degrees(Normals normals) {
  for (Vec3& n : normals) n = Eigen::AngleAxisd(20 * M_PI / 180, n.unitOrthogonal()) * n;
  return normals;
}

// The distance from a point on the cube's surface to its nearest edge.
double distance_to_edge(const Vec3& p) {
  const Vec3 a = p.cwiseAbs();
  double d = 2;
  for (int axis = 0; axis < 3; ++axis)
    if (a[axis] < 1 - 1e-9) d = std::min(d, 1 - a[axis]);
  return d;
}

TEST_CASE("where no second face is in the ball, voting hands over the fallback normal, next to an edge it still votes",
          "[geometry]") {
  const GridCube cube;
  std::mt19937_64 rng(13);
  const Points noisy = jittered(cube.points, 0.25 * cube.spacing, rng);
  const KdTree tree(noisy);
  const Normals fallback = turned_by_20_degrees(cube.normals);
  Normals normals = cube.normals, hedged;
  vote_normals(noisy, tree, cube.spacing, normals, nullptr, {}, &hedged, &fallback);
  size_t far = 0, far_fallback = 0, near = 0, near_voted = 0;
  for (size_t i = 0; i < noisy.size(); ++i) {
    if (cube.on_edge[i]) continue;
    const Vec3 a = cube.points[i].cwiseAbs();
    const int at_side = (a.array() > 1 - 1e-9).count();
    const double to_edge = distance_to_edge(cube.points[i]);
    REQUIRE(at_side == 1);
    if (to_edge > 4 * cube.spacing) {  // the vote's ball (2 spacings) holds one face only
      ++far;
      if (normals[i] == fallback[i] && hedged[i] == fallback[i]) ++far_fallback;
    } else if (to_edge < 1.5 * cube.spacing) {  // the first row beside an edge
      ++near;
      if (angle_deg(normals[i], fallback[i]) > 5) ++near_voted;
    }
  }
  REQUIRE(far > 1000);
  CHECK(far_fallback == far);
  REQUIRE(near > 100);
  // Measured: 92 of 528 vote; the others' rival plane scores under the second-face share
  // (0.7 of the winner's), which hands them the fallback.
  CHECK(near_voted > near / 8);
}

TEST_CASE("on a nearly clean cloud the second face is seen beyond the plane tolerance", "[geometry]") {
  // A filtered cloud has σ̂ well below r_avg, so τ is about 0.2 r_avg: the other face's plane,
  // one spacing or more away, scores nothing in the vote. Whether the ball holds a second face
  // must not depend on that, or the points beside an edge take the fallback.
  const GridCube cube;
  std::mt19937_64 rng(17);
  const Points near_clean = jittered(cube.points, 0.02 * cube.spacing, rng);
  const KdTree tree(near_clean);
  const Normals fallback = turned_by_20_degrees(cube.normals);
  Normals normals = cube.normals, hedged;
  vote_normals(near_clean, tree, cube.spacing, normals, nullptr, {}, &hedged, &fallback);
  size_t beside = 0, voted = 0, on_face = 0;
  for (size_t i = 0; i < near_clean.size(); ++i) {
    if (cube.on_edge[i]) continue;
    const double to_edge = distance_to_edge(cube.points[i]);
    if (to_edge < 0.9 * cube.spacing || to_edge > 1.6 * cube.spacing) continue;  // one to 1.5 spacings from an edge
    ++beside;
    if (angle_deg(normals[i], fallback[i]) > 5) ++voted;
    if (angle_deg(normals[i], cube.normals[i]) < 5) ++on_face;
  }
  REQUIRE(beside > 200);
  INFO(voted << " of " << beside << " voted, " << on_face << " on their own face");
  // Measured: 105 of 528 vote, all on their own face (the rival face's plane scores 0.4-0.5 of
  // the winner's one spacing from the edge, below the share of 0.7 that spares smooth shapes).
  // Testing the vote S instead, with its factor for the plane's distance to p, 0 of 528 voted.
  CHECK(voted > 0.15 * beside);
  CHECK(on_face > 0.95 * voted);
}
