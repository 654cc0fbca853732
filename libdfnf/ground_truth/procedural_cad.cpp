// Random CAD-like solids. CGAL stays in this translation unit: the booleans run on an exact
// kernel (the checks of the rounded result are ground_truth/solid_mesh.h).
#include "ground_truth/procedural_cad.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.h"
#include "ground_truth/solid_mesh.h"

namespace dfnf {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<Exact::Point_3>;
using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
// Tries to place one more primitive before the shape keeps the ones it has.
constexpr int kTriesPerPrimitive = 4;
// A difference that leaves less than this share of the volume has eaten the solid.
constexpr double kMinVolumeKept = 0.2;
// A primitive that changes the volume by less than this share (inside a union, outside a
// difference) adds no feature and is drawn again.
constexpr double kMinVolumeChange = 0.005;
// Share of the differences that drill a long thin cylinder instead of cutting a primitive.
constexpr double kHoleProbability = 0.35;
// Interior angles of a random prism cross-section; smaller ones are the wedge's job.
constexpr double kMinPolygonAngleDeg = 25.0;
// The hole cutter is longer than any base (diagonal ≤ √3) so that it goes through.
constexpr double kHoleLength = 2.5;

void check_params(const ProceduralCadParams& p) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw Error(fmt::format("ProceduralCadParams: {}", what));
  };
  require(p.min_primitives >= 1, "min_primitives must be >= 1");
  require(p.max_primitives >= p.min_primitives, "max_primitives must be >= min_primitives");
  require(p.difference_probability >= 0 && p.difference_probability <= 1, "difference_probability must be in [0, 1]");
  require(p.min_segments >= 3, "min_segments must be >= 3");
  require(p.max_segments >= p.min_segments, "max_segments must be >= min_segments");
  require(p.min_wedge_angle_deg > 0 && p.min_wedge_angle_deg < 180, "min_wedge_angle_deg must be in (0, 180)");
  require(p.max_wedge_angle_deg >= p.min_wedge_angle_deg && p.max_wedge_angle_deg < 180,
          "max_wedge_angle_deg must be in [min_wedge_angle_deg, 180)");
  require(p.aligned_probability >= 0 && p.aligned_probability <= 1, "aligned_probability must be in [0, 1]");
  require(p.min_relative_size > 0, "min_relative_size must be > 0");
  require(p.max_relative_size >= p.min_relative_size, "max_relative_size must be >= min_relative_size");
  require(p.min_face_height > 0, "min_face_height must be > 0");
  require(p.max_attempts >= 1, "max_attempts must be >= 1");
}

// ---- Primitives, in a local frame centred near the origin, outward counter-clockwise faces.

// A prism over the counter-clockwise convex `polygon`, z in [-half_height, half_height]. Caps
// are fans from a centre vertex when `centre_fan` (fine polygons), else from corner 0.
TriangleMesh make_prism(const std::vector<Vec2>& polygon, double half_height, bool centre_fan) {
  const int n = static_cast<int>(polygon.size());
  TriangleMesh m;
  for (double z : {-half_height, half_height})
    for (const Vec2& q : polygon) m.vertices.emplace_back(q.x(), q.y(), z);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.faces.push_back({i, j, n + j});
    m.faces.push_back({i, n + j, n + i});
  }
  if (centre_fan) {
    Vec2 c = Vec2::Zero();
    for (const Vec2& q : polygon) c += q;
    c /= n;
    const int bottom = 2 * n, top = 2 * n + 1;
    m.vertices.emplace_back(c.x(), c.y(), -half_height);
    m.vertices.emplace_back(c.x(), c.y(), half_height);
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      m.faces.push_back({bottom, j, i});
      m.faces.push_back({top, n + i, n + j});
    }
  } else {
    for (int i = 1; i + 1 < n; ++i) {
      m.faces.push_back({0, i + 1, i});
      m.faces.push_back({n, n + i, n + i + 1});
    }
  }
  return m;
}

std::vector<Vec2> make_circle(int segments, double radius) {
  std::vector<Vec2> c;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * kPi * i / segments;
    c.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return c;
}

// A cone (top_radius 0: an apex vertex) or a frustum, axis z, z in [-half_height, half_height].
TriangleMesh make_frustum(int segments, double radius, double top_radius, double half_height) {
  if (top_radius > 0) {
    TriangleMesh m = make_prism(make_circle(segments, radius), half_height, /*centre_fan=*/true);
    for (Vec3& v : m.vertices)
      if (v.z() > 0) v.head<2>() *= top_radius / radius;
    return m;
  }
  TriangleMesh m;
  for (const Vec2& q : make_circle(segments, radius)) m.vertices.emplace_back(q.x(), q.y(), -half_height);
  const int bottom = segments, apex = segments + 1;
  m.vertices.emplace_back(0, 0, -half_height);
  m.vertices.emplace_back(0, 0, half_height);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    m.faces.push_back({bottom, j, i});
    m.faces.push_back({i, j, apex});
  }
  return m;
}

double polygon_min_angle_deg(const std::vector<Vec2>& poly) {
  const int n = static_cast<int>(poly.size());
  double smallest = 180;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = poly[(i + n - 1) % n] - poly[i], b = poly[(i + 1) % n] - poly[i];
    smallest = std::min(smallest, std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) * 180 / kPi);
  }
  return smallest;
}

bool is_convex_ccw(const std::vector<Vec2>& poly) {
  const int n = static_cast<int>(poly.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 a = poly[(i + 1) % n] - poly[i], b = poly[(i + 2) % n] - poly[(i + 1) % n];
    if (a.x() * b.y() - a.y() * b.x() <= 0) return false;
  }
  return true;
}

// A random convex triangle or quad of about `radius`, centred on its vertex mean.
std::vector<Vec2> draw_polygon(PortableRandom& rng, int corners, double radius) {
  for (;;) {
    std::vector<double> gaps(corners);
    for (double& g : gaps) g = rng.uniform(0.5, 1.5);
    const double total = std::accumulate(gaps.begin(), gaps.end(), 0.0);
    double angle = rng.uniform(0, 2 * kPi);
    std::vector<Vec2> poly;
    for (double g : gaps) {
      const double r = radius * rng.uniform(0.7, 1.0);
      poly.emplace_back(r * std::cos(angle), r * std::sin(angle));
      angle += 2 * kPi * g / total;
    }
    if (!is_convex_ccw(poly) || polygon_min_angle_deg(poly) < kMinPolygonAngleDeg) continue;
    Vec2 c = Vec2::Zero();
    for (const Vec2& q : poly) c += q;
    for (Vec2& q : poly) q -= c / corners;
    return poly;
  }
}

struct Primitive {
  TriangleMesh mesh;  // local frame
  std::string description;
};

enum class Kind { kBox, kCylinder, kCone, kPrism, kWedge, kCount };

// A primitive of about `size` (the base has size 1).
Primitive draw_primitive(PortableRandom& rng, const ProceduralCadParams& params, double size) {
  const auto kind = static_cast<Kind>(rng.integer(0, static_cast<int>(Kind::kCount) - 1));
  const double half_height = size * rng.uniform(0.2, 0.5);
  switch (kind) {
    case Kind::kBox: {
      const double hx = size * rng.uniform(0.2, 0.5), hy = size * rng.uniform(0.2, 0.5);
      const std::vector<Vec2> rect{{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
      return {make_prism(rect, half_height, /*centre_fan=*/false),
              fmt::format("box {:.2f}x{:.2f}x{:.2f}", 2 * hx, 2 * hy, 2 * half_height)};
    }
    case Kind::kCylinder: {
      const int segments = rng.integer(params.min_segments, params.max_segments);
      const double r = size * rng.uniform(0.15, 0.45);
      return {make_prism(make_circle(segments, r), half_height, /*centre_fan=*/true),
              fmt::format("cylinder r{:.2f} h{:.2f} {}seg", r, 2 * half_height, segments)};
    }
    case Kind::kCone: {
      const int segments = rng.integer(params.min_segments, params.max_segments);
      const double r = size * rng.uniform(0.2, 0.45);
      const double top = rng.chance(0.4) ? 0.0 : r * rng.uniform(0.2, 0.8);
      return {make_frustum(segments, r, top, half_height),
              top > 0 ? fmt::format("frustum r{:.2f}/{:.2f} h{:.2f} {}seg", r, top, 2 * half_height, segments)
                      : fmt::format("cone r{:.2f} h{:.2f} {}seg", r, 2 * half_height, segments)};
    }
    case Kind::kPrism: {
      const int corners = rng.chance(0.5) ? 3 : 4;
      return {make_prism(draw_polygon(rng, corners, size * rng.uniform(0.25, 0.5)), half_height, false),
              fmt::format("{}-prism h{:.2f}", corners == 3 ? "tri" : "quad", 2 * half_height)};
    }
    default: {
      const double angle_deg = rng.uniform(params.min_wedge_angle_deg, params.max_wedge_angle_deg);
      const double angle = angle_deg * kPi / 180;
      const double a = size * rng.uniform(0.4, 0.9), b = size * rng.uniform(0.4, 0.9);
      std::vector<Vec2> tri{{0, 0}, {a, 0}, {b * std::cos(angle), b * std::sin(angle)}};
      const Vec2 c = (tri[0] + tri[1] + tri[2]) / 3;
      for (Vec2& q : tri) q -= c;
      return {make_prism(tri, half_height, false), fmt::format("wedge {:.0f}deg h{:.2f}", angle_deg, 2 * half_height)};
    }
  }
}

Mat3 draw_rotation(PortableRandom& rng, bool aligned) {
  if (aligned) {
    // A cyclic permutation of the axes then quarter turns about z, exactly: the primitive's
    // faces stay parallel to the base's.
    Mat3 p = Mat3::Zero();
    const int k = rng.integer(0, 2);
    for (int i = 0; i < 3; ++i) p((i + k) % 3, i) = 1;
    Mat3 q = Mat3::Identity();
    const Mat3 quarter = (Mat3() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished();
    for (int t = rng.integer(0, 3); t > 0; --t) q = quarter * q;
    return p * q;
  }
  // Shoemake's uniform random unit quaternion.
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2),
                             b * std::sin(2 * kPi * u3));
  return q.normalized().toRotationMatrix();
}

// ---- Conversions and measures.

ExactMesh to_exact(const TriangleMesh& m, const Mat3& rotation, const Vec3& centre) {
  ExactMesh out;
  std::vector<ExactMesh::Vertex_index> ids;
  for (const Vec3& v : m.vertices) {
    const Vec3 p = rotation * v + centre;
    ids.push_back(out.add_vertex(Exact::Point_3(p.x(), p.y(), p.z())));
  }
  for (const auto& f : m.faces) out.add_face(ids[f[0]], ids[f[1]], ids[f[2]]);
  return out;
}

TriangleMesh to_double(const ExactMesh& m) {
  TriangleMesh out;
  std::vector<int> index(m.number_of_vertices() + m.number_of_removed_vertices(), -1);
  for (auto v : m.vertices()) {
    // Rounded from the exact value: the lazy kernel's own to_double returns an interval's
    // midpoint, which depends on what was computed before.
    const auto& p = CGAL::exact(m.point(v));
    index[v] = static_cast<int>(out.vertices.size());
    out.vertices.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  for (auto f : m.faces()) {
    std::array<int, 3> face{};
    int c = 0;
    for (auto v : m.vertices_around_face(m.halfedge(f))) face[c++] = index[v];
    out.faces.push_back(face);
  }
  return sort_canonically(out);
}

// An area-weighted random point of the surface.
Vec3 draw_surface_point(PortableRandom& rng, const TriangleMesh& m) {
  std::vector<double> cumulative;
  double total = 0;
  for (const auto& f : m.faces) {
    total += (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm();
    cumulative.push_back(total);
  }
  const size_t i = std::min<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), rng.uniform() * total) -
                                        cumulative.begin(),
                                    m.faces.size() - 1);
  double s = rng.uniform(), t = rng.uniform();
  if (s + t > 1) s = 1 - s, t = 1 - t;
  const auto& f = m.faces[i];
  return m.vertices[f[0]] + s * (m.vertices[f[1]] - m.vertices[f[0]]) + t * (m.vertices[f[2]] - m.vertices[f[0]]);
}

// One draw: the base, then primitives added or subtracted. Returns false with `why` set when
// the draw must be redrawn.
bool draw_shape(uint64_t seed, const ProceduralCadParams& params, TriangleMesh* mesh, std::string* description,
                std::string* why) {
  PortableRandom rng(seed);
  const int count = rng.integer(params.min_primitives, params.max_primitives);
  Primitive base = draw_primitive(rng, params, 1.0);
  ExactMesh solid = to_exact(base.mesh, Mat3::Identity(), Vec3::Zero());
  TriangleMesh approx = to_double(solid);
  double volume = signed_volume(approx);
  *description = base.description;
  int placed = 1;
  for (int tries = 0; placed < count && tries < (count - 1) * kTriesPerPrimitive; ++tries) {
    const bool subtract = rng.chance(params.difference_probability);
    const bool hole = subtract && rng.chance(kHoleProbability);
    const double size = rng.uniform(params.min_relative_size, params.max_relative_size);
    Primitive tool;
    if (hole) {
      const int segments = rng.integer(params.min_segments, params.max_segments);
      const double r = size * rng.uniform(0.1, 0.3);
      tool = {make_prism(make_circle(segments, r), kHoleLength / 2, /*centre_fan=*/true),
              fmt::format("hole r{:.2f} {}seg", r, segments)};
    } else {
      tool = draw_primitive(rng, params, size);
    }
    const Mat3 rotation = draw_rotation(rng, rng.chance(params.aligned_probability));
    // Off the surface by a little: an aligned primitive centred exactly on a face would put
    // its own vertices within rounding of that face's plane (cos(π/2) is not 0 in double),
    // and corefinement would make vertices 1e-17 apart.
    const Vec3 centre = draw_surface_point(rng, approx) + size * rng.uniform(0.02, 0.15) * rng.direction();
    ExactMesh a = solid, b = to_exact(tool.mesh, rotation, centre), result;
    const bool ok = subtract ? PMP::corefine_and_compute_difference(a, b, result)
                             : PMP::corefine_and_compute_union(a, b, result);
    if (!ok || result.number_of_faces() == 0) continue;
    auto component = result.add_property_map<ExactMesh::Face_index, std::size_t>("f:component", 0).first;
    if (PMP::connected_components(result, component) != 1) continue;
    result.remove_property_map(component);
    TriangleMesh next = to_double(result);
    const double next_volume = signed_volume(next);
    if (next_volume < kMinVolumeKept * volume || std::abs(next_volume - volume) < kMinVolumeChange * volume) continue;
    solid = std::move(result);
    approx = std::move(next);
    volume = next_volume;
    *description += fmt::format(" {} {}", subtract ? '-' : '+', tool.description);
    ++placed;
  }
  if (placed < params.min_primitives) {
    *why = fmt::format("only {} of {} primitives could be placed", placed, params.min_primitives);
    return false;
  }
  *mesh = normalize_canonically(std::move(approx));
  *why = find_solid_defect(*mesh, params.min_face_height);
  return why->empty();
}

}  // namespace

ProceduralCad make_procedural_cad(uint64_t seed, const ProceduralCadParams& params) {
  check_params(params);
  ProceduralCad out;
  redraw_until_valid("make_procedural_cad", "ProceduralCadParams", seed, params.max_attempts,
                     [&](uint64_t draw_seed, int attempt, std::string* why) {
                       out = ProceduralCad{};
                       out.attempt = attempt;
                       return draw_shape(draw_seed, params, &out.mesh, &out.description, why);
                     });
  return out;
}

TriangleMesh make_procedural_cad_mesh(uint64_t seed, const ProceduralCadParams& params) {
  return make_procedural_cad(seed, params).mesh;
}

}  // namespace dfnf
