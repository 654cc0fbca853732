// Random smooth solids: a smooth union of signed distances, meshed by CGAL's Mesh_3. CGAL
// stays in this translation unit.
#include "ground_truth/procedural_smooth.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "core/error.h"
#include "ground_truth/solid_mesh.h"

namespace dfnf {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Domain = CGAL::Labeled_mesh_domain_3<Kernel>;
using Triangulation = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using Complex = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation>;
using Criteria = CGAL::Mesh_criteria_3<Triangulation>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

constexpr double kPi = 3.14159265358979323846;

void check_params(const ProceduralSmoothParams& p) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw Error(fmt::format("ProceduralSmoothParams: {}", what));
  };
  require(p.min_limbs >= 0, "min_limbs must be >= 0");
  require(p.max_limbs >= p.min_limbs, "max_limbs must be >= min_limbs");
  require(p.max_fins >= 0, "max_fins must be >= 0");
  require(p.min_thickness > 0, "min_thickness must be > 0");
  require(p.max_thickness >= p.min_thickness, "max_thickness must be >= min_thickness");
  require(p.facet_size > 0, "facet_size must be > 0");
  require(p.facet_distance > 0, "facet_distance must be > 0");
  require(p.max_dihedral_deg > 0 && p.max_dihedral_deg < 90, "max_dihedral_deg must be in (0, 90)");
  require(p.min_face_height > 0, "min_face_height must be > 0");
  require(p.max_attempts >= 1, "max_attempts must be >= 1");
}

// ---- Signed distances (negative inside), in the body's units (its largest radius is 1).

// An ellipsoid: centre, rotation to its axes, radii. A bound of the true distance that is exact
// on the surface and keeps its sign, which is all the smooth union and the mesher need.
struct Ellipsoid {
  Vec3 centre;
  Mat3 axes;  // columns: the ellipsoid's axes
  Vec3 radii;
  double distance(const Vec3& p) const {
    const Vec3 q = axes.transpose() * (p - centre);
    const double k0 = q.cwiseQuotient(radii).norm();
    const double k1 = q.cwiseQuotient(radii.cwiseProduct(radii)).norm();
    if (k1 < 1e-12) return -radii.minCoeff();
    return k0 * (k0 - 1) / k1;
  }
};

// The convex hull of two balls (a, ra) and (b, rb), |ra - rb| < |b - a|. In the plane of the
// axis and p, with y along the axis from a and x ≥ 0 off it, the side is the line tangent to
// both circles; its outward normal is (cos θ, sin θ) with sin θ = (ra − rb) / |b − a|.
struct RoundCone {
  Vec3 a, b;
  double ra, rb;
  double distance(const Vec3& p) const {
    const double length = (b - a).norm();
    const Vec3 axis = (b - a) / length;
    const double y = (p - a).dot(axis), x = (p - a - y * axis).norm();
    const double sin_t = (ra - rb) / length, cos_t = std::sqrt(1 - sin_t * sin_t);
    const double along_side = -x * sin_t + y * cos_t;  // 0 at a's tangent point, length·cos θ at b's
    if (along_side < 0) return std::hypot(x, y) - ra;
    if (along_side > length * cos_t) return std::hypot(x, y - length) - rb;
    return x * cos_t + y * sin_t - ra;
  }
};

// A C¹ smooth minimum: equal to min(a, b) where they differ by more than k, and rounded over
// a width of about k where they meet.
double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k / 4;
}

struct Shape {
  Ellipsoid body;
  std::vector<std::pair<Ellipsoid, double>> ellipsoids;  // fins and knobs, with their blend width
  std::vector<std::pair<RoundCone, double>> cones;       // limb segments, with their blend width
  double distance(const Vec3& p) const {
    double d = body.distance(p);
    for (const auto& [cone, blend] : cones) d = smooth_min(d, cone.distance(p), blend);
    for (const auto& [ellipsoid, blend] : ellipsoids) d = smooth_min(d, ellipsoid.distance(p), blend);
    return d;
  }
};

Mat3 random_rotation(PortableRandom& rng) {
  Eigen::Quaterniond q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  if (q.norm() < 1e-6) q = Eigen::Quaterniond::Identity();
  return q.normalized().toRotationMatrix();
}

// A point of the body's surface in a random direction, and the outward normal there.
std::pair<Vec3, Vec3> body_surface_point(PortableRandom& rng, const Ellipsoid& body) {
  const Vec3 d = rng.direction();
  const Vec3 local = d / d.cwiseQuotient(body.radii).norm();
  const Vec3 normal = local.cwiseQuotient(body.radii.cwiseProduct(body.radii)).normalized();
  return {body.centre + body.axes * local, body.axes * normal};
}

// The box round the parts' bounding balls.
std::pair<Vec3, Vec3> skeleton_box(const Shape& s) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  auto add = [&](const Vec3& c, double r) {
    lo = lo.cwiseMin(c - Vec3::Constant(r));
    hi = hi.cwiseMax(c + Vec3::Constant(r));
  };
  add(s.body.centre, s.body.radii.maxCoeff());
  for (const auto& [cone, blend] : s.cones) add(cone.a, cone.ra), add(cone.b, cone.rb);
  for (const auto& [e, blend] : s.ellipsoids) add(e.centre, e.radii.maxCoeff());
  return {lo, hi};
}

double skeleton_diagonal(const Shape& s) {
  const auto [lo, hi] = skeleton_box(s);
  return (hi - lo).norm();
}

// The parts, with thicknesses drawn relative to the skeleton's diagonal (drawn first with unit
// thickness) so that the finished shape's thin parts have the thickness asked for.
Shape draw_parts(PortableRandom& rng, const ProceduralSmoothParams& params, std::string* description) {
  Shape shape;
  shape.body = {Vec3::Zero(), random_rotation(rng), Vec3(1.0, rng.uniform(0.4, 0.85), rng.uniform(0.25, 0.6))};
  *description = fmt::format("body 1.00x{:.2f}x{:.2f}", shape.body.radii.y(), shape.body.radii.z());
  struct Limb {
    std::vector<Vec3> joints;
    bool knob;
  };
  std::vector<Limb> limbs(rng.integer(params.min_limbs, params.max_limbs));
  for (Limb& limb : limbs) {
    const auto [start, normal] = body_surface_point(rng, shape.body);
    Vec3 direction = (normal + 0.6 * rng.direction()).normalized();
    limb.joints = {start - 0.1 * normal, start + rng.uniform(0.5, 1.2) * direction};
    if (rng.chance(0.6)) {
      direction = (direction + rng.uniform(0.4, 1.0) * rng.direction()).normalized();
      limb.joints.push_back(limb.joints.back() + rng.uniform(0.3, 0.9) * direction);
    }
    limb.knob = rng.chance(0.35);
  }
  struct Fin {
    Vec3 centre, normal;
    double length, width;
  };
  std::vector<Fin> fins(rng.integer(0, params.max_fins));
  for (Fin& fin : fins) {
    const auto [centre, normal] = body_surface_point(rng, shape.body);
    fin = {centre, normal, rng.uniform(0.3, 0.6), rng.uniform(0.2, 0.4)};
  }
  // The skeleton's size, with every part as thin as a line.
  Shape skeleton = shape;
  for (const Limb& limb : limbs)
    for (size_t j = 1; j < limb.joints.size(); ++j)
      skeleton.cones.push_back({{limb.joints[j - 1], limb.joints[j], 0.0, 0.0}, 0.0});
  const double diagonal = skeleton_diagonal(skeleton);
  auto thickness = [&] { return diagonal * rng.uniform(params.min_thickness, params.max_thickness); };
  for (const Limb& limb : limbs) {
    double radius = thickness();
    const double root = radius;
    for (size_t j = 1; j < limb.joints.size(); ++j) {
      const double next = radius * rng.uniform(0.6, 1.0);
      const double length = (limb.joints[j] - limb.joints[j - 1]).norm();
      const double end_radius = std::max(next, radius - 0.5 * length);  // taper well below the side's limit
      shape.cones.push_back({{limb.joints[j - 1], limb.joints[j], radius, end_radius}, radius * rng.uniform(0.8, 1.6)});
      radius = end_radius;
    }
    std::string knob;
    if (limb.knob) {
      const double r = radius * rng.uniform(1.6, 2.8);
      shape.ellipsoids.push_back({{limb.joints.back(), random_rotation(rng), Vec3(r, r * rng.uniform(0.6, 1.0), r * rng.uniform(0.6, 1.0))}, radius});
      knob = " knob";
    }
    *description += fmt::format(" + limb r{:.3f} {}seg{}", root / diagonal, limb.joints.size() - 1, knob);
  }
  for (const Fin& fin : fins) {
    const double half = thickness();
    // The fin's third axis along the body's normal, so that it stands out of the surface.
    Mat3 axes;
    const Vec3 n = fin.normal;
    const Vec3 t = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
    const double turn = rng.uniform(0, kPi);
    const Vec3 u = std::cos(turn) * t + std::sin(turn) * n.cross(t);
    axes.col(0) = n, axes.col(1) = u, axes.col(2) = n.cross(u);
    shape.ellipsoids.push_back({{fin.centre, axes, Vec3(fin.length, fin.width, half)}, half * rng.uniform(1.0, 2.0)});
    *description += fmt::format(" + fin t{:.3f}", half / diagonal);
  }
  return shape;
}

TriangleMesh mesh_shape(const Shape& shape, const ProceduralSmoothParams& params, uint64_t seed) {
  // A bounding sphere as wide as the parts' box, centred in it, holds every part.
  const auto [lo, hi] = skeleton_box(shape);
  const Vec3 centre = 0.5 * (lo + hi);
  const double diagonal = (hi - lo).norm();
  const std::function<double(const Kernel::Point_3&)> function = [&shape](const Kernel::Point_3& p) {
    return shape.distance(Vec3(p.x(), p.y(), p.z()));
  };
  CGAL::Random random(static_cast<unsigned int>(seed & 0x7fffffff));
  namespace p = CGAL::parameters;
  const Domain domain = Domain::create_implicit_mesh_domain(
      function, Kernel::Sphere_3(Kernel::Point_3(centre.x(), centre.y(), centre.z()), diagonal * diagonal),
      p::relative_error_bound = 1e-7, p::p_rng = &random);
  const Criteria criteria(p::facet_angle = 25, p::facet_size = params.facet_size * diagonal,
                          p::facet_distance = params.facet_distance * diagonal);
  const Complex complex = CGAL::make_mesh_3<Complex>(domain, criteria, p::no_perturb(), p::no_exude(), p::manifold());
  SurfaceMesh surface;
  CGAL::facets_in_complex_3_to_triangle_mesh(complex, surface);
  TriangleMesh mesh;
  for (auto v : surface.vertices()) {
    const auto& q = surface.point(v);
    mesh.vertices.emplace_back(q.x(), q.y(), q.z());
  }
  for (auto f : surface.faces()) {
    std::array<int, 3> face{};
    int c = 0;
    for (auto v : surface.vertices_around_face(surface.halfedge(f))) face[c++] = static_cast<int>(v);
    mesh.faces.push_back(face);
  }
  if (!mesh.faces.empty() && signed_volume(mesh) < 0)
    for (auto& f : mesh.faces) std::swap(f[1], f[2]);
  return mesh;
}

bool draw_shape(uint64_t seed, const ProceduralSmoothParams& params, ProceduralSmooth* out, std::string* why) {
  PortableRandom rng(seed);
  const Shape shape = draw_parts(rng, params, &out->description);
  TriangleMesh mesh = mesh_shape(shape, params, seed);
  if (mesh.faces.size() < 4) {
    *why = "the mesher found no surface";
    return false;
  }
  out->mesh = normalize_canonically(std::move(mesh));
  *why = find_solid_defect(out->mesh, params.min_face_height);
  if (!why->empty()) return false;
  out->max_dihedral_deg = max_dihedral_turn_deg(out->mesh);
  if (out->max_dihedral_deg > params.max_dihedral_deg) {
    *why = fmt::format("adjacent faces turn by {:.1f} deg", out->max_dihedral_deg);
    return false;
  }
  return true;
}

}  // namespace

double max_dihedral_turn_deg(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> face_of_edge;  // directed edge -> its face
  for (int i = 0; i < static_cast<int>(mesh.faces.size()); ++i)
    for (int c = 0; c < 3; ++c) face_of_edge[{mesh.faces[i][c], mesh.faces[i][(c + 1) % 3]}] = i;
  auto normal = [&](int f) {
    const auto& v = mesh.faces[f];
    return (mesh.vertices[v[1]] - mesh.vertices[v[0]]).cross(mesh.vertices[v[2]] - mesh.vertices[v[0]]).normalized();
  };
  double largest = 0;
  for (const auto& [edge, f] : face_of_edge) {
    if (edge.first > edge.second) continue;
    const auto twin = face_of_edge.find({edge.second, edge.first});
    if (twin == face_of_edge.end()) continue;
    const double c = std::clamp(normal(f).dot(normal(twin->second)), -1.0, 1.0);
    largest = std::max(largest, std::acos(c) * 180 / kPi);
  }
  return largest;
}

ProceduralSmooth make_procedural_smooth(uint64_t seed, const ProceduralSmoothParams& params) {
  check_params(params);
  ProceduralSmooth out;
  redraw_until_valid("make_procedural_smooth", "ProceduralSmoothParams", seed, params.max_attempts,
                     [&](uint64_t draw_seed, int attempt, std::string* why) {
                       out = ProceduralSmooth{};
                       out.attempt = attempt;
                       return draw_shape(draw_seed, params, &out, why);
                     });
  return out;
}

TriangleMesh make_procedural_smooth_mesh(uint64_t seed, const ProceduralSmoothParams& params) {
  return make_procedural_smooth(seed, params).mesh;
}

}  // namespace dfnf
