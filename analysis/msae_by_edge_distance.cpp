// Where the surface-GT MSAE of a result comes from: its points binned by their distance to the
// mesh's sharp set Ψ (in units of the dataset's r_avg), with each bin's share of points, its
// own MSAE, its share of the total, the share of its points off by 30° or more (a wrong face,
// mostly) and the MSAE of the rest (the rounding). Near an edge the nearest clean sample lies on either
// face, so a normal that picks one face costs the whole dihedral angle when it picks wrong.
// A second table sorts the feature points (by their source sample's label) that are 30° or
// more off by what went wrong: the surface GT is neither of the source's two face normals (the
// nearest clean sample lies on a third face, or the surface is curved there), the normal is the
// other face's, it lies between the two faces (a hedge), or it is off both. A last line gives the
// share of points off the mesh by more than 0.4 r_avg and their share of the squared distance.
//
//   build/analysis/msae_by_edge_distance -d build/demo/dataset --mesh fandisk --level 0.01
//   (continued) -i build/demo/clouds/fandisk_0.01_jet_normals.ply -i build/demo/clouds/fandisk_0.01_dfnf_normals.ply
// --exact-surface replaces each input's normals by the normal of the mesh triangle nearest to each
// point: what a perfect estimator of the true surface scores against the sample-based surface GT.
// --baseline NAME [--baseline-k K] replaces them by a classical estimator's at the same positions
// (a filtered cloud's, say: how much of the error is the geometry's and how much the estimator's).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <cstdio>
#include <filesystem>

#include "baselines/normal_baselines.h"
#include "core/error.h"
#include "data/dataset_config.h"
#include "data/manifest.h"
#include "geometry/kd_tree.h"
#include "ground_truth/sharp_set.h"
#include "io/point_cloud_io.h"
#include "metrics/evaluate_result.h"
#include "metrics/normal_error.h"
#include "metrics/surface_distance.h"

using namespace dfnf;
namespace fs = std::filesystem;

namespace {

// a / b, or 0 for an empty bin (a perfect input has total 0).
double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

// A normal this far off has mostly picked the wrong face; below it, the error is rounding.
constexpr double kWrongAngle = 30 * M_PI / 180;

void print_wrong_feature_normals(const PointLabels& labels, const Normals& surface, const Normals& normals,
                                 const std::vector<double>& angles, double total) {
  const double near = 15 * M_PI / 180;
  const char* kinds[] = {"GT on neither face", "the other face", "between the faces", "off both faces"};
  double count[4] = {0, 0, 0, 0}, sum[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < angles.size(); ++i) {
    if (!labels.feature[i] || angles[i] < kWrongAngle) continue;
    const Vec3 &n1 = labels.n1[i], &n2 = labels.n2[i];
    const Vec3 axis = n1.cross(n2);
    int kind = 3;
    if (std::min(normal_angle(surface[i], n1), normal_angle(surface[i], n2)) > near)
      kind = 0;
    else if (std::min(normal_angle(normals[i], n1), normal_angle(normals[i], n2)) < near)
      kind = 1;
    else if (axis.norm() > 1e-9 && normal_angle(normals[i], axis) > M_PI / 2 - near)
      kind = 2;
    count[kind] += 1;
    sum[kind] += angles[i] * angles[i];
  }
  std::printf("  feature points off by 30 deg or more:\n  %-20s %8s %8s\n", "what went wrong", "points", "of total");
  for (int k = 0; k < 4; ++k) std::printf("  %-20s %8.3f %8.3f\n", kinds[k], count[k] / angles.size(), ratio(sum[k], total));
}

// Where the RMSE comes from: the points that the filter left off the surface by more than
// 0.4 r_avg, and their share of the squared distance. On anchor at 1 % (seed 7) they were 7 % of
// dfnf's points after κ = 6 and 56 % of its squared distance; with the oracle's exact normals,
// 2.4 % and 75 % (among them points that the noise carried across a concave edge, which the
// update slides along their own face's plane, never onto the other face).
void print_lifted_points(const std::vector<double>& distances, const ManifestEntry& entry) {
  const double lifted_at = 0.4 * entry.r_avg;
  double lifted = 0, squared = 0, lifted_squared = 0;
  for (const double d : distances) {
    squared += d * d;
    if (d > lifted_at) {
      lifted += 1;
      lifted_squared += d * d;
    }
  }
  std::printf("  off the mesh by more than 0.4 r_avg: %.3f of the points, %.3f of the squared distance (RMSE %.3f x1e-3 D)\n",
              lifted / distances.size(), ratio(lifted_squared, squared),
              rmse_per_mille(distances, entry.diagonal));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"surface-GT MSAE binned by the distance to the sharp edges"};
  std::string dataset, mesh_name, meshes = default_meshes_dir();
  double level = 0.01;
  std::vector<std::string> inputs;
  bool exact_surface = false;
  std::string baseline;
  int baseline_k = 100;
  app.add_option("-d,--dataset", dataset, "dataset folder (with manifest.tsv)")->required();
  app.add_option("--mesh", mesh_name, "mesh name in the manifest")->required();
  app.add_option("--level", level, "noise level");
  app.add_option("--meshes", meshes, "folder of NAME.off");
  app.add_option("-i,--input", inputs, "result clouds with normals, in the noisy cloud's order")->required();
  CLI::Option* exact_option = app.add_flag("--exact-surface", exact_surface,
               "score, at each input's positions, the normal of the mesh triangle nearest to each point instead of its own");
  app.add_option("--baseline", baseline, "score, at each input's positions, this classical estimator's normals instead of its own (pca, jet, vcm, bf)")
      ->excludes(exact_option);
  app.add_option("--baseline-k", baseline_k, "the neighbour count of pca and jet (and of bf's initial normals)");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string manifest = (fs::path(dataset) / "manifest.tsv").string();
    const ManifestEntry entry = find_manifest_entry(read_manifest(manifest), mesh_name, level, manifest);
    const ResultScorer scorer(entry, dataset, meshes);
    const TriangleMesh& mesh = scorer.mesh();
    const Points sharp_set = sample_sharp_set(mesh, detect_sharp_features(mesh), entry.r_avg / 8);
    // A mesh without sharp edges puts every point in the last bin.
    const std::unique_ptr<KdTree> sharp = sharp_set.empty() ? nullptr : std::make_unique<KdTree>(sharp_set);
    const std::vector<double> edges = {0, 0.5, 1, 2, 3, 5, 1e300};
    for (const std::string& path : inputs) {
      PointCloud cloud = read_point_cloud(path);
      if (!cloud.has_normals()) throw Error(path + ": no normals");
      std::string source;
      if (exact_surface) {
        cloud.normals = nearest_face_normals(cloud.points, mesh);
        source = " (the nearest triangle's normal)";
      } else if (!baseline.empty()) {
        NormalBaselineParams params;
        params.pca.k = params.jet.k = params.bilateral.initial.k = baseline_k;
        cloud.normals = estimate_baseline_normals(baseline, cloud.points, params);
        source = " (" + baseline + " at its positions)";
      }
      const Normals surface = scorer.surface_normals(cloud.points);
      const std::vector<double> angles = normal_angles(cloud.normals, surface);
      // Per bin: all points, and those off by 30° or more (a wrong face, say) apart from the rest.
      std::vector<double> sum(edges.size() - 1, 0.0), count(edges.size() - 1, 0.0);
      std::vector<double> wrong_sum(edges.size() - 1, 0.0), wrong_count(edges.size() - 1, 0.0);
      double total = 0;
      for (size_t i = 0; i < angles.size(); ++i) {
        double d2 = std::numeric_limits<double>::infinity();
        if (sharp) sharp->nearest(cloud.points[i], &d2);
        const double d = std::sqrt(d2) / entry.r_avg;
        size_t bin = 0;
        while (bin + 2 < edges.size() && d >= edges[bin + 1]) ++bin;
        sum[bin] += angles[i] * angles[i];
        count[bin] += 1;
        if (angles[i] >= kWrongAngle) {
          wrong_sum[bin] += angles[i] * angles[i];
          wrong_count[bin] += 1;
        }
        total += angles[i] * angles[i];
      }
      std::printf("%s%s: MSAE %.4f\n  %-12s %8s %8s %8s %8s %8s\n", path.c_str(),
                  source.c_str(), total / angles.size(), "d/r_avg", "points", "MSAE",
                  "of total", ">=30deg", "MSAE<30");
      for (size_t b = 0; b < sum.size(); ++b) {
        const double rest = count[b] - wrong_count[b];
        std::printf("  [%4.1f,%4.1f) %8.3f %8.4f %8.3f %8.3f %8.4f\n", edges[b], std::min(edges[b + 1], 99.0),
                    count[b] / angles.size(), ratio(sum[b], count[b]), ratio(sum[b], total), ratio(wrong_count[b], count[b]),
                    ratio(sum[b] - wrong_sum[b], rest));
      }
      print_wrong_feature_normals(scorer.labels(), surface, cloud.normals, angles, total);
      print_lifted_points(distances_to_mesh(cloud.points, mesh), entry);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "msae_by_edge_distance: %s\n", e.what());
    return 1;
  }
}
