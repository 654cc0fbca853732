#include "data/labeled_cloud.h"

#include "core/error.h"
#include "geometry/weld_vertices.h"
#include "ground_truth/resolved_creases.h"
#include "noise/gaussian_noise.h"

namespace dfnf {

uint64_t derive_seed(uint64_t base, const std::string& name, uint64_t purpose) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  uint64_t z = h ^ (base * 0x9E3779B97F4A7C15ull) ^ (purpose * 0xD1B54A32D192ED03ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

MeshGroundTruth prepare_mesh_ground_truth(const std::string& name, TriangleMesh mesh, uint64_t seed,
                                          const GroundTruthParams& params) {
  MeshGroundTruth truth;
  truth.name = name;
  truth.seed = seed;
  weld_coincident_vertices(mesh);
  truth.diagonal = bounding_box_diagonal(mesh.vertices);
  if (!(truth.diagonal > 0)) throw Error(name + ": the mesh's bounding box is empty");
  if (params.rotate) {
    truth.rotation = random_rotation(derive_seed(seed, name, 1));
    mesh.vertices = rotate(mesh.vertices, truth.rotation);
  }
  truth.mesh = std::move(mesh);
  SamplingParams sampling = params.sampling;
  sampling.seed = derive_seed(seed, name, 2);
  if (params.scan.viewpoints > 0) {
    VirtualScanParams scanner = params.scan;
    scanner.samples = sampling.num_points;
    scanner.seed = sampling.seed;
    scanner.range_noise = 0;
    VirtualScan scan = virtual_scan(truth.mesh, scanner);
    truth.clean = {std::move(scan.clean), std::move(scan.normals), std::move(scan.faces)};
    truth.sight = std::move(scan.sight);
  } else {
    truth.clean = sample_mesh_by_area(truth.mesh, sampling);
  }
  truth.clean_tree = std::make_unique<KdTree>(truth.clean.points);
  truth.sharp = detect_sharp_features(truth.mesh, params.sharp);
  AverageSpacingParams spacing = params.spacing;
  spacing.threads = params.threads;
  truth.clean_spacing = compute_average_spacing(truth.clean.points, *truth.clean_tree, spacing);
  if (params.crease_scale > 0)
    truth.sharp = keep_resolved_creases(truth.mesh, truth.sharp, truth.clean, *truth.clean_tree,
                                        {params.crease_scale * truth.clean_spacing,
                                         params.crease_min_length * truth.clean_spacing, params.sharp.angle_deg});
  return truth;
}

LabeledCloud make_labeled_cloud(const MeshGroundTruth& truth, double level, uint64_t noise_seed,
                                const GroundTruthParams& params) {
  if (!(level >= 0)) throw Error(truth.name + ": noise level must be a non-negative fraction of the diagonal");
  LabeledCloud cloud;
  cloud.level = level;
  cloud.sigma = level * truth.diagonal;
  cloud.noise_seed = noise_seed;
  cloud.noisy = truth.sight.empty() ? add_gaussian_noise(truth.clean.points, cloud.sigma, noise_seed)
                                    : add_range_noise(truth.clean.points, truth.sight, cloud.sigma, noise_seed);
  const KdTree noisy_tree(cloud.noisy);
  AverageSpacingParams spacing = params.spacing;
  spacing.threads = params.threads;
  cloud.r_avg = compute_average_spacing(cloud.noisy, noisy_tree, spacing);
  const Points psi = sample_sharp_set(truth.mesh, truth.sharp, cloud.r_avg / 2);
  cloud.sharp_points = psi.size();
  LabelParams labels = params.labels;
  labels.threads = params.threads;
  cloud.labels = compute_point_labels(cloud.noisy, noisy_tree, cloud.r_avg, truth.clean, *truth.clean_tree, psi, labels);
  return cloud;
}

}  // namespace dfnf
