// How the balance threshold |w1-w2|/(w1+w2) < t trades feature points kept for the
// reliability of their dominant normal, on a noise-free and noisy cube (the documentation of
// LabelParams::balance_threshold quotes this). "Right" = the dominant normal is the normal of
// the face the point lies on; points within 0.2 of a corner are left out.
//
//   build/analysis/balance_study
#include <algorithm>
#include <cstdio>

#include "data/labeled_cloud.h"

using namespace dfnf;

namespace {
TriangleMesh cube() {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.faces.push_back({q[0], q[1], q[2]});
    mesh.faces.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}
}  // namespace

int main() {
  std::printf("%-7s %-9s %-22s %s\n", "noise", "threshold", "feature points kept", "dominant normal right");
  for (double level : {0.0, 0.005, 0.01}) {
    for (double threshold : {0.03, 0.06, 0.1, 0.15}) {
      GroundTruthParams params;
      params.rotate = false;
      params.labels.balance_threshold = threshold;
      const MeshGroundTruth truth = prepare_mesh_ground_truth("cube", cube(), 1, params);
      const LabeledCloud cloud = make_labeled_cloud(truth, level, 2, params);
      size_t features = 0, kept = 0, right = 0;
      for (size_t i = 0; i < cloud.noisy.size(); ++i) {
        if (!cloud.labels.feature[i]) continue;
        const Vec3& q = cloud.noisy[i];
        Vec3 a = q.cwiseAbs();
        int axis = 0;
        a.maxCoeff(&axis);
        std::sort(a.data(), a.data() + 3);
        if (a[0] > 0.8) continue;  // near a corner
        ++features;
        if (cloud.labels.balance[i]) continue;
        ++kept;
        Vec3 own = Vec3::Zero();
        own[axis] = q[axis] > 0 ? 1 : -1;
        right += std::abs(cloud.labels.n1[i].dot(own)) > 0.99;
      }
      std::printf("%-7.3f %-9.2f %-22.2f %.3f\n", level, threshold, double(kept) / features, double(right) / kept);
    }
  }
}
