#pragma once
/// \file
/// filter_point_cloud (infer/point_cloud_filter.h) on a cloud held in spatial tiles, one at a
/// time, by one process or by the ranks of a c10d group (train/distributed.h), so that memory
/// is bounded by the tile size, not by the cloud's.
///
/// The cloud is split once (geometry/spatial_tiles.h, on the input positions); every point is
/// the core of one tile for the whole run, and the tiles' columns live in a TileStore folder.
/// Each stage of a pass is a sweep over the tiles: a tile is loaded with its halo, every point
/// within the stage's reach of the box of the tile's core, the stage runs on that part, and the
/// core's answers are written back. The reaches (infer/pass_stages.h):
///   - r_avg's k nearest neighbours, the update's k nearest neighbours (over its `iterations`
///     hops) and the noise fits: measured on the part and checked, the tile being loaded again
///     with a wider halo until they fit;
///   - the maps: r (+ r_avg for a perturbed centre); voting: max(R_v, R_f)·r_avg.
/// A point whose neighbours lie beyond 4 × its tile's median reach (an isolated point) does not
/// widen the halo: it is computed from the points the halo holds (TiledPassSummary::stragglers).
/// The quantities of the whole cloud (r_avg and its band, the medians behind σ̂ of the voting,
/// of the update and of the surface, the RMS moves) are reduced over the tiles between sweeps:
/// medians exactly (core/global_quantile.h), sums exactly (core/exact_sum.h), and every
/// neighbourhood is read in index order (geometry/kd_tree.h), and a map's network output does
/// not depend on the other maps of its batch (infer/pass_stages.h). So every point but the
/// stragglers gets filter_point_cloud's bits, and nothing depends on the number of ranks. The
/// bits matter: the passes amplify a difference in the last bit of a position into a label
/// flip a pass later. Rank r runs the tiles t with
/// t mod world_size = r; rank 0 splits the input and reads the result.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/types.h"
#include "infer/inference_params.h"
#include "infer/point_cloud_filter.h"

namespace dfnf {

class Distributed;
class TileStore;
struct OutlierParams;

/// The fewest core points a tile may be asked to hold.
constexpr size_t kMinimumTilePoints = 1000;

struct TiledRunParams {
  size_t tile_points = 500000;  ///< core points per tile, at most
  std::string folder;           ///< the TileStore's folder, new or empty, shared by the ranks; removed at the end
};

/// What the log reports of each pass (the per-point fields of PassResult stay in the tiles).
struct TiledPassSummary {
  double r_avg = 0, noise = 0, moved = 0;
  size_t points = 0, features = 0;
  /// Points whose neighbours lie beyond 4 × their tile's median reach (isolated ones): computed
  /// from the points within their tile's halo, not from the whole cloud; the most of any stage.
  size_t stragglers = 0;
  /// The most points any tile was loaded with, its halo included, in this pass: what a
  /// rank's stages hold at once.
  size_t largest_tile = 0;
  std::string stopped;
  int update_k = 0;  ///< neighbours of the pass's position update (noise_adapted_update_k)
};

/// `(pass, passes, stage, tile, tiles)` as each tile of a sweep starts (tile from 0) and, with
/// tile = tiles, as the sweep ends; `passes` as in filter_point_cloud's ProgressCallback.
using TileProgress = std::function<void(int pass, int passes, const char* stage, size_t tile, size_t tiles)>;

class TiledFilter {
 public:
  /// Throws dfnf::Error for tile_points below kMinimumTilePoints, or a folder that exists and is not empty
  /// (rank 0 checks) or cannot be made.
  TiledFilter(Distributed& group, const TiledRunParams& run, const InferenceParams& params);
  ~TiledFilter();

  /// Rank 0 passes the input cloud (the others an empty one): splits it into tiles in the
  /// folder. Every rank then learns the tiles' boxes.
  void load(const Points& cloud);
  /// After load(), before run(): flags statistical outliers as flag_statistical_outliers does
  /// (filter/statistical_outliers.h; each point's exact k nearest, found tile by tile, and the
  /// exact median and MAD over the tiles), and runs the passes as filter_point_cloud_excluding
  /// (infer/point_cloud_filter.h) does: the inliers alone make up every neighbourhood, each
  /// outlier takes its nearest inlier's normal and, when points move, is finally moved onto the
  /// filtered surface by the update with its k nearest inliers. Returns the number flagged.
  /// Throws dfnf::Error for too few points for k, or a tile whose points are all outliers.
  size_t exclude_outliers(const OutlierParams& outliers);
  /// Runs the passes with `models` (which load() does not need: a caller may free the input
  /// before loading them); `on_pass` after each (on every rank).
  void run(ModelSet& models, const std::function<void(int iteration, const TiledPassSummary&)>& on_pass = {},
           const TileProgress& on_progress = {});
  /// After run(): orients the normals as orient_normals' "mst" does (geometry/orient_normals.h),
  /// tile by tile: each tile's tree spans the tile with a halo of 8·r_avg, and the tiles are
  /// then turned, along a maximum spanning tree of their seams, to agree with their neighbours
  /// on the halo points they share, from the tile that holds the highest point. Returns the
  /// points the tiles' trees left unoriented (counted in every tile whose halo holds them).
  size_t orient_by_tree(int k);
  /// The result of input points [first, first + count): final positions, reported normals
  /// (oriented after orient_by_tree; an outlier's as its nearest inlier's), scores ϖ and
  /// feature flags (0 for outliers), and with `outlier` the outlier flags, in input order.
  /// Within run()'s on_pass, the rows of that pass (outliers where they started).
  void read_rows(size_t first, size_t count, Points& points, Normals& normals, std::vector<float>& scores,
                 std::vector<uint8_t>& feature, std::vector<uint8_t>* outlier = nullptr) const;
  size_t size() const { return points_; }
  size_t tiles() const;
  const StageTimes& times() const { return times_; }
  /// Removes the folder's columns (also done by the destructor).
  void remove_tiles() noexcept;

 private:
  struct State;
  std::unique_ptr<State> state_;
  size_t points_ = 0;
  StageTimes times_;
};

}  // namespace dfnf
