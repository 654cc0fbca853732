#pragma once
/// \file
/// Height maps of spherical patches (paper §4, Fig. 2; docs/method.md, "Height maps").
///
/// For a centre p (a cloud point, or a perturbed copy p̃ of one):
///   1. χ = the cloud points within r = radius_scale·r_avg of p (kd-tree radius search);
///   2. E = [μ1 μ2 μ3], the unique PCA frame of χ (geometry/pca_frame.h), its covariance about
///      p (the paper) or about χ's centroid (frame_center);
///   3. each p_i goes to cell (col, row) = ⌊((p_i−p)·μ1 + r)/(2r)·m⌋, ⌊((p_i−p)·μ2 + r)/(2r)·m⌋
///      with height (p_i−p)·μ3 / r, so that maps do not depend on the cloud's scale; when two
///      points share a cell the smaller |height| wins;
///   4. every empty cell becomes the Gaussian-weighted mean of the filled cells closer than
///      η = m/6 cells, weight exp(−d²/σ_g²) with σ_g = η/2.5 (paper Eq. 4); a cell with no
///      filled cell that close stays 0.
/// Maps are m×m floats, row-major, row = μ2 cell, column = μ1 cell.
///
/// A patch with fewer than `min_points` points (an isolated point) has no usable frame: its map
/// is all zeros, its frame the identity, and it is reported invalid rather than thrown, so that
/// one outlier does not stop a whole cloud.
#include <cstdint>
#include <vector>

#include "core/types.h"
#include "geometry/pca_frame.h"

namespace dfnf {

class KdTree;

struct HeightMapParams {
  int size = 48;              ///< m, cells per side
  double radius_scale = 5.0;  ///< r = radius_scale · r_avg
  double eta_cells = 8.0;     ///< η, in cells (paper: m/6 = 8)
  double sigma_ratio = 2.5;   ///< σ_g = η / sigma_ratio
  int min_points = 4;         ///< fewer points in the patch (centre included) → invalid patch
  FrameCenter frame_center = FrameCenter::Point;  ///< the covariance about p (paper Eq. 1) or χ's centroid
  int threads = 0;            ///< for the batch calls; 0 = all cores
};

/// Many maps at once, in one contiguous buffer ready to be wrapped as a B×1×m×m tensor.
struct HeightMapBatch {
  int size = 0;                 ///< m
  std::vector<float> maps;      ///< B×1×m×m
  std::vector<Mat3> frames;     ///< B eigen-frames E (columns μ1 μ2 μ3): n = E·n_local
  std::vector<uint8_t> valid;   ///< B, 0 = too few points in the patch
  size_t count() const { return frames.size(); }
};

class HeightMapGenerator {
 public:
  /// `cloud` and `tree` (built over `cloud`) must outlive the generator.
  /// Throws dfnf::Error for r_avg ≤ 0, a size < 2, non-positive radii, or a cloud with fewer
  /// than min_points points.
  HeightMapGenerator(const Points& cloud, const KdTree& tree, double r_avg, const HeightMapParams& params = {});

  /// Maps of the patches about cloud points `indices` (each < N).
  HeightMapBatch compute(const std::vector<Index>& indices) const;
  /// Maps about arbitrary centres (for perturbed feature points).
  HeightMapBatch compute_at(const Points& centers) const;

  /// The same into caller-owned buffers: `maps` B×m×m, `frames` B, `valid` B (may be null).
  /// Items run in parallel; each writes only its own slots, so the result does not depend on
  /// the thread count.
  void compute_into(const Vec3* centers, size_t count, float* maps, Mat3* frames, uint8_t* valid) const;
  void compute_into(const Index* indices, size_t count, float* maps, Mat3* frames, uint8_t* valid) const;

  /// Per-thread scratch space for compute_one(); reuse it across calls.
  struct Workspace {
    std::vector<std::pair<size_t, double>> neighbors;
    std::vector<float> best_abs;  // |height| kept in each cell; ∞ = empty
    std::vector<float> numerator, denominator;
    std::vector<int> filled;
  };
  /// One map into `map` (m×m) and its frame; false for an invalid (too sparse) patch.
  /// For callers that run their own parallel loop over maps of several clouds.
  bool compute_one(const Vec3& center, float* map, Mat3& frame, Workspace& ws) const;

  double radius() const { return radius_; }
  int size() const { return params_.size; }
  const Points& cloud() const { return cloud_; }

 private:
  template <class CenterAt>
  void run_parallel(size_t count, CenterAt center_at, float* maps, Mat3* frames, uint8_t* valid) const;

  /// The Gaussian kernel as one row span per dy: columns −half_width..half_width, weights
  /// stored from dx = −reach, so that the splat's inner loop runs over contiguous cells.
  struct KernelRow {
    int dy, half_width;
    std::vector<float> weights;  ///< 2·reach + 1, zero beyond half_width
  };
  int reach_ = 0;
  const Points& cloud_;
  const KdTree& tree_;
  HeightMapParams params_;
  double radius_;
  std::vector<KernelRow> kernel_;
};

}  // namespace dfnf
