#include "infer/tiled_filter.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <type_traits>

#include "core/error.h"
#include "core/exact_sum.h"
#include "core/global_quantile.h"
#include "core/runtime.h"
#include "core/threads.h"
#include "filter/position_update.h"
#include "filter/statistical_outliers.h"
#include "geometry/average_spacing.h"
#include "geometry/kd_tree.h"
#include "geometry/normal_voting.h"
#include "geometry/orient_normals.h"
#include "geometry/spatial_tiles.h"
#include "geometry/surface_noise.h"
#include "infer/model_set.h"
#include "infer/pass_stages.h"
#include "infer/tile_store.h"
#include "train/distributed.h"

namespace dfnf {

namespace {

// A zero of a column's type (Eigen's vectors are left uninitialised by their default constructor).
template <class T>
T zero_of() {
  if constexpr (std::is_arithmetic_v<T>) return T(0);
  else return T::Zero();
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A fixed reach is widened by this share, so that a neighbour at exactly the radius is in.
constexpr double kReachMargin = 1e-6;
// A point whose neighbours lie farther than this × the tile's median reach (an isolated point,
// as the spacing band would call it) does not widen the halo: it is computed from the points
// the halo holds, and counted.
constexpr double kStragglerReach = 4.0;
// The update's halo in the next pass: this × the reach its dependency cone needed in this one.
constexpr double kNextPassMargin = 1.1;

// The reach a tile's halo must cover for `reaches` (one per row): the largest that is at most
// kStragglerReach × their median; `stragglers` receives how many lie beyond `halo` and that.
double certified_reach(const std::vector<double>& reaches, double halo, size_t* stragglers) {
  if (reaches.empty()) return 0;
  std::vector<double> sorted = reaches;
  const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  const double cap = kStragglerReach * *middle;
  double needed = 0;
  size_t beyond = 0;
  for (const double r : reaches) {
    if (std::isnan(r)) throw Error("tiles: a neighbourhood of NaN size (NaN coordinates?)");
    if (r <= cap) needed = std::max(needed, r);
    else if (r > halo) ++beyond;
  }
  if (stragglers) *stragglers = beyond;
  return needed;
}

struct Box {
  Vec3 lower = Vec3::Constant(kInfinity), upper = Vec3::Constant(-kInfinity);
  void add(const Vec3& p) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
};

double squared_gap(const Box& a, const Box& b) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double gap = std::max({0.0, a.lower[k] - b.upper[k], b.lower[k] - a.upper[k]});
    d2 += gap * gap;
  }
  return d2;
}

// One tile with its halo: every point within `halo` of the box of the tile's core, in input
// order (so that ties between points resolve as on the whole cloud).
struct LocalSet {
  std::vector<uint64_t> index;                        // input index, ascending
  Points points;                                      // current positions
  std::vector<std::pair<uint32_t, uint32_t>> source;  // (tile, row in its columns)
  std::vector<size_t> core;                           // the tile's own rows, in its order
  bool complete = false;                              // holds the whole cloud

  template <class T>
  std::vector<T> column(const TileStore& store, const std::string& name) const {
    return column<T>(store, name, zero_of<T>());
  }
  template <class T>
  std::vector<T> column(const TileStore& store, const std::string& name, const T& fill) const {
    std::vector<T> values(points.size(), fill);
    std::map<uint32_t, std::vector<size_t>> by_tile;
    for (size_t i = 0; i < source.size(); ++i) by_tile[source[i].first].push_back(i);
    for (const auto& [tile, locals] : by_tile) {
      const std::vector<T> whole = store.read<T>(tile, name);
      for (const size_t i : locals) values[i] = whole.at(source[i].second);
    }
    return values;
  }
  template <class T>
  std::vector<T> core_values(const std::vector<T>& local) const {
    std::vector<T> out(core.size());
    for (size_t r = 0; r < core.size(); ++r) out[r] = local[core[r]];
    return out;
  }
};

}  // namespace

struct TiledFilter::State {
  State(Distributed& g, const TiledRunParams& r, const InferenceParams& p) : group(g), run(r), params(p), store(r.folder) {}
  Distributed& group;
  TiledRunParams run;
  ModelSet* models = nullptr;  // during run()
  InferenceParams params;
  TileStore store;
  std::vector<Box> boxes;
  std::map<std::string, std::vector<double>> last_halo;  // per stage, per tile: the halo to try first in the next pass
  int pass = 0, planned = 1;
  TileProgress progress;
  double r_avg = 0;            // the last pass's
  size_t stragglers = 0;       // this pass's, the most of any stage (certified_reach)
  size_t stage_stragglers = 0;
  size_t largest_local = 0;    // this pass's, on this rank: the most points a tile was loaded with
  double next_halo = 0;        // set by a sweep's work that knows a narrower halo for the next pass
  void count_stragglers(size_t count) { stage_stragglers += count; }
  // Writes a k-nearest stage's answers when their reaches fit the halo (certified_reach) and
  // returns the reach they need, for sweep().
  double write_certified(size_t tile, const LocalSet& local, double halo, const std::vector<double>& reaches,
                         const std::string& column, const std::vector<double>& values) {
    size_t beyond = 0;
    const double needed = certified_reach(reaches, halo, &beyond);
    if (needed <= halo || local.complete) {
      store.write(tile, column, values);
      count_stragglers(local.complete ? 0 : beyond);
    }
    return needed;
  }
  std::vector<double> turns;       // after orient_by_tree, on rank 0: ±1 per part of a tile
  std::vector<size_t> part_first;  // tile t's parts are turns[part_first[t] ...]
  mutable std::vector<size_t> cursor;  // read_rows: per tile, the first row not yet read
  mutable std::vector<std::vector<uint64_t>> outlier_inputs;  // read_rows: each tile's outliers' input indices
  mutable size_t next_first = 0;

  size_t tiles() const { return boxes.size(); }
  bool mine(size_t t) const { return static_cast<int>(t % static_cast<size_t>(group.world_size())) == group.rank(); }

  LocalSet gather(size_t t, double halo) const {
    const double h2 = halo * halo;
    struct Entry {
      uint64_t index;
      uint32_t tile, row;
      Vec3 point;
    };
    std::vector<Entry> entries;
    for (size_t u = 0; u < tiles(); ++u) {
      const bool own = u == t;
      if (!own && !(squared_gap(boxes[u], boxes[t]) <= h2)) continue;
      const std::vector<uint64_t> index = store.read<uint64_t>(u, "index");
      const Points points = store.read<Vec3>(u, "position");
      for (size_t r = 0; r < index.size(); ++r)
        if (own || squared_distance_to_box(points[r], boxes[t].lower, boxes[t].upper) <= h2)
          entries.push_back({index[r], static_cast<uint32_t>(u), static_cast<uint32_t>(r), points[r]});
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.index < b.index; });
    LocalSet local;
    local.index.reserve(entries.size());
    local.points.reserve(entries.size());
    local.source.reserve(entries.size());
    for (size_t i = 0; i < entries.size(); ++i) {
      local.index.push_back(entries[i].index);
      local.points.push_back(entries[i].point);
      local.source.emplace_back(entries[i].tile, entries[i].row);
      if (entries[i].tile == t) local.core.push_back(i);
    }
    local.complete = entries.size() == points_total;
    return local;
  }
  size_t points_total = 0;

  // The largest of `value` over the ranks (one sum per rank: the group reduces sums only).
  size_t max_over_ranks(size_t value) {
    size_t largest = 0;
    for (int r = 0; r < group.world_size(); ++r)
      largest = std::max(largest, static_cast<size_t>(group.sum(r == group.rank() ? static_cast<double>(value) : 0.0)));
    return largest;
  }

  // Runs `work(t, local, halo)` on each of this rank's tiles, loaded with a halo of `halo` or
  // wider: work returns the reach its answers needed, and a tile whose reach exceeds its halo
  // is loaded again with a wider one (work must then have written nothing). Then waits for
  // every rank.
  template <class Work>
  void sweep(const char* stage, double halo, Work work) {
    std::vector<double>& sufficed = last_halo[stage];
    sufficed.resize(tiles(), 0.0);
    for (size_t t = 0; t < tiles(); ++t) {
      if (!mine(t)) continue;
      if (progress) progress(pass, planned, stage, t, tiles());
      double h = std::max(halo, sufficed[t]);
      for (;;) {
        const LocalSet local = gather(t, h);
        largest_local = std::max(largest_local, local.points.size());
        const double needed = work(t, local, h);
        if (needed <= h || local.complete) break;
        if (!(needed >= 0)) throw Error("tiles: a stage asked for a halo of " + std::to_string(needed));
        h = std::max(needed * 1.25, h * 1.5);
      }
      sufficed[t] = next_halo > 0 ? std::min(next_halo, h) : h;
      next_halo = 0;
      release_free_memory();  // the next tile's arrays, of other sizes, start from a trimmed heap
    }
    stragglers = std::max(stragglers, static_cast<size_t>(group.sum(static_cast<double>(stage_stragglers))));
    stage_stragglers = 0;
    if (progress) progress(pass, planned, stage, tiles(), tiles());
  }

  // A tile's sums, as the partials of exact sums (core/exact_sum.h): merged over the tiles,
  // they give the bits that the whole cloud summed in one process gives.
  void write_sums(size_t t, const std::string& name, const std::vector<ExactSum>& sums) const {
    std::vector<double> flat{static_cast<double>(sums.size())};
    for (const ExactSum& sum : sums) {
      flat.push_back(static_cast<double>(sum.partials().size()));
      flat.insert(flat.end(), sum.partials().begin(), sum.partials().end());
    }
    store.write(t, name, flat);
  }
  // The values of the sums `name` over every tile.
  std::vector<double> total_sums(const std::string& name) const {
    std::vector<ExactSum> total;
    for (size_t t = 0; t < tiles(); ++t) {
      const std::vector<double> flat = store.read<double>(t, name);
      const size_t count = static_cast<size_t>(flat.at(0));
      total.resize(count);
      size_t at = 1;
      for (size_t k = 0; k < count; ++k) {
        const size_t length = static_cast<size_t>(flat.at(at++));
        for (size_t j = 0; j < length; ++j) total[k].add(flat.at(at++));
      }
    }
    std::vector<double> values;
    for (const ExactSum& sum : total) values.push_back(sum.value());
    return values;
  }

  // The k-th smallest (k = count / 2, the median as nth_element takes it) of the values of column
  // `name` over every tile, NaN not counted; `empty` if there is none.
  double median(const std::string& name, double empty) {
    const auto count_over_mine = [&](uint64_t key, bool all) {
      uint64_t count = 0;
      for (size_t t = 0; t < tiles(); ++t)
        if (mine(t)) {
          const std::vector<double> values = store.read<double>(t, name);
          count += all ? values.size() - static_cast<size_t>(std::count_if(values.begin(), values.end(),
                                                                          [](double v) { return std::isnan(v); }))
                       : count_at_most(values, key);
        }
      return static_cast<uint64_t>(group.sum(static_cast<double>(count)));
    };
    const uint64_t total = count_over_mine(0, true);
    if (total == 0) return empty;
    return kth_smallest(total / 2, total, [&](uint64_t key) { return count_over_mine(key, false); });
  }

  // --- statistical outliers (exclude_outliers): the tiles then hold the inliers alone, "index"
  // numbers them among the inliers (the rows of filter_point_cloud_excluding's filtered cloud)
  // and "input" keeps their input index; each tile's own outliers are in its "outlier.*" columns.
  bool excluded = false;

  struct Found {
    double d2;
    uint64_t index;
    uint32_t tile, row;
  };
  // The k nearest points of the tiles (their positions now) to each of `queries`, nearest first,
  // ties by ascending index, as KdTree::knn_search over the whole cloud gives them: query q's
  // are found[q·k, q·k + count[q]). One tile at a time, `first` first, each tile visited for the
  // queries whose k-th candidate so far lies no nearer than the tile's box.
  void nearest_over_tiles(const Points& queries, size_t k, size_t first, int threads, std::vector<Found>& found,
                          std::vector<uint32_t>& count) const {
    const size_t q = queries.size();
    found.assign(q * k, Found{0, 0, 0, 0});
    count.assign(q, 0);
    Box asked;  // the queries' box: a tile farther from it than every k-th candidate holds none
    for (const Vec3& p : queries) asked.add(p);
    std::vector<size_t> order;  // `first`, then the others nearest first
    for (size_t u = 0; u < tiles(); ++u)
      if (u != first) order.push_back(u);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return squared_gap(boxes[a], asked) < squared_gap(boxes[b], asked); });
    order.insert(order.begin(), first);
    std::vector<uint8_t> asks(q);
    for (const size_t u : order) {
      if (queries.empty()) break;
      if (u != first) {
        double farthest = 0;  // the largest k-th candidate distance (∞ while a query has fewer)
        for (size_t i = 0; i < q && farthest < kInfinity; ++i)
          farthest = count[i] < k ? kInfinity : std::max(farthest, found[i * k + k - 1].d2);
        if (squared_gap(boxes[u], asked) > farthest) continue;
      }
      const long all = static_cast<long>(q);
#pragma omp parallel for num_threads(resolve_threads(threads)) schedule(static)
      for (long i = 0; i < all; ++i)
        asks[static_cast<size_t>(i)] =
            count[static_cast<size_t>(i)] < k ||
            squared_distance_to_box(queries[static_cast<size_t>(i)], boxes[u].lower, boxes[u].upper) <=
                found[static_cast<size_t>(i) * k + k - 1].d2;
      std::vector<size_t> asking;
      for (size_t i = 0; i < q; ++i)
        if (asks[i]) asking.push_back(i);
      if (asking.empty()) continue;
      const Points points = store.read<Vec3>(u, "position");
      const std::vector<uint64_t> index = store.read<uint64_t>(u, "index");
      const KdTree tree(points);
      const long m = static_cast<long>(asking.size());
#pragma omp parallel num_threads(resolve_threads(threads))
      {
        std::vector<Neighbor> near;
        std::vector<Found> merged;
#pragma omp for schedule(dynamic, 256)
        for (long a = 0; a < m; ++a) {
          const size_t i = asking[static_cast<size_t>(a)];
          tree.knn_search(queries[i], k, near);
          merged.assign(found.begin() + static_cast<std::ptrdiff_t>(i * k),
                        found.begin() + static_cast<std::ptrdiff_t>(i * k + count[i]));
          for (const Neighbor& nb : near)
            merged.push_back({nb.second, index[nb.first], static_cast<uint32_t>(u), static_cast<uint32_t>(nb.first)});
          std::sort(merged.begin(), merged.end(), [](const Found& x, const Found& y) {
            return x.d2 < y.d2 || (x.d2 == y.d2 && x.index < y.index);
          });
          count[i] = static_cast<uint32_t>(std::min(k, merged.size()));
          std::copy(merged.begin(), merged.begin() + count[i], found.begin() + static_cast<std::ptrdiff_t>(i * k));
        }
      }
    }
  }

  // Gives each of this rank's tiles' outliers the reported normal of its nearest inlier
  // ("outlier.normal", and that inlier's place in "outlier.near_tile"/"outlier.near_row") and
  // a position ("outlier.position"): where it started, or with `project`, moved by the
  // position update with its k nearest inliers as its only neighbours, their sharp normals,
  // as filter_point_cloud_excluding does. Then waits for every rank.
  void place_outliers(bool project, const PositionUpdateParams& update) {
    const size_t k = project ? static_cast<size_t>(update.k) : 1;
    for (size_t t = 0; t < tiles(); ++t) {
      if (!mine(t)) continue;
      const Points start = store.read<Vec3>(t, "outlier.start");
      std::vector<Found> found;
      std::vector<uint32_t> count;
      nearest_over_tiles(start, k, t, update.threads, found, count);
      // The columns each query needs, one tile's at a time.
      Normals normal(start.size(), Vec3::UnitZ()), near_normal(found.size(), Vec3::Zero());
      Points near_point(found.size(), Vec3::Zero());
      std::vector<uint32_t> near_tile(start.size(), 0), near_row(start.size(), 0);
      std::map<uint32_t, std::vector<size_t>> by_tile;  // slots of `found`
      for (size_t i = 0; i < start.size(); ++i)
        for (size_t j = 0; j < count[i]; ++j)  // k = 1 unless projecting
          by_tile[found[i * k + j].tile].push_back(i * k + j);
      for (const auto& [u, slots] : by_tile) {
        const Normals reported = store.read<Vec3>(u, "reported");
        const Normals sharp = project ? store.read<Vec3>(u, "sharp") : Normals{};
        const Points position = project ? store.read<Vec3>(u, "position") : Points{};
        for (const size_t slot : slots) {
          const Found& f = found[slot];
          if (slot % k == 0) {
            normal[slot / k] = reported.at(f.row);
            near_tile[slot / k] = f.tile;
            near_row[slot / k] = f.row;
          }
          if (project) {
            near_normal[slot] = sharp.at(f.row);
            near_point[slot] = position.at(f.row);
          }
        }
      }
      Points placed = start;
      if (project)
        for (size_t i = 0; i < start.size(); ++i) {
          const auto first = static_cast<std::ptrdiff_t>(i * k), last = first + static_cast<std::ptrdiff_t>(count[i]);
          placed[i] = project_onto_planes(start[i], Points(near_point.begin() + first, near_point.begin() + last),
                                          Normals(near_normal.begin() + first, near_normal.begin() + last),
                                          update.iterations);
        }
      store.write(t, "outlier.position", placed);
      store.write(t, "outlier.normal", normal);
      store.write(t, "outlier.near_tile", near_tile);
      store.write(t, "outlier.near_row", near_row);
    }
    group.barrier();
  }

  void read_boxes() {
    for (size_t t = 0; t < tiles(); ++t) {
      const Points corners = store.read<Vec3>(t, "box");
      boxes[t].lower = corners.at(0);
      boxes[t].upper = corners.at(1);
    }
  }
  void write_box(size_t t, const Points& points) const {
    Box box;
    for (const Vec3& p : points) box.add(p);
    store.write<Vec3>(t, "box", {box.lower, box.upper});
  }
};

TiledFilter::TiledFilter(Distributed& group, const TiledRunParams& run, const InferenceParams& params) {
  if (run.tile_points < kMinimumTilePoints)
    throw Error("tiles: tile_points must be at least " + std::to_string(kMinimumTilePoints) + ", not " +
                std::to_string(run.tile_points));
  if (run.folder.empty()) throw Error("tiles: no folder for the tiles was given");
  // Everything in the folder at the end is then the run's own, and removing it removes no file
  // of the user's.
  std::error_code error;
  if (group.is_main() && std::filesystem::exists(run.folder, error) &&
      !(std::filesystem::is_directory(run.folder, error) && std::filesystem::is_empty(run.folder, error)))
    throw Error(run.folder + ": the tiles' folder must be new or empty (a killed run's tiles? remove them)");
  state_ = std::make_unique<State>(group, run, params);
}

TiledFilter::~TiledFilter() { remove_tiles(); }

size_t TiledFilter::tiles() const { return state_->tiles(); }

void TiledFilter::remove_tiles() noexcept {
  if (state_ && state_->group.is_main()) state_->store.remove();
}

void TiledFilter::load(const Points& cloud) {
  State& s = *state_;
  if (s.group.is_main()) {
    if (cloud.empty()) throw Error("tiles: the cloud is empty");
    TileParams split;
    split.max_points = s.run.tile_points;
    const std::vector<Tile> tiles = make_tiles(cloud, split);
    for (size_t t = 0; t < tiles.size(); ++t) {
      const std::vector<uint64_t> index(tiles[t].core.begin(), tiles[t].core.end());
      Points points(index.size());
      for (size_t r = 0; r < index.size(); ++r) points[r] = cloud[index[r]];
      s.store.write(t, "index", index);
      s.store.write(t, "position", points);
      s.store.write(t, "start", points);
      s.write_box(t, points);
    }
    s.store.write<uint64_t>(0, "run", {tiles.size(), cloud.size()});
  }
  s.group.barrier();
  const std::vector<uint64_t> run = s.store.read<uint64_t>(0, "run");
  s.boxes.assign(run.at(0), Box());
  s.points_total = points_ = run.at(1);
  s.read_boxes();
}

size_t TiledFilter::exclude_outliers(const OutlierParams& outliers) {
  State& s = *state_;
  if (s.excluded) throw Error("tiles: the outliers were excluded already");
  if (outliers.k < 1 || s.points_total <= static_cast<size_t>(outliers.k))
    throw Error("outliers: " + std::to_string(s.points_total) + " points are too few for k = " + std::to_string(outliers.k));
  const size_t k = static_cast<size_t>(outliers.k) + 1;  // each point finds itself too
  // The mean distance of each point to its k nearest others, as flag_statistical_outliers takes it.
  for (size_t t = 0; t < s.tiles(); ++t) {
    if (!s.mine(t)) continue;
    const Points points = s.store.read<Vec3>(t, "position");
    const std::vector<uint64_t> index = s.store.read<uint64_t>(t, "index");
    std::vector<State::Found> found;
    std::vector<uint32_t> count;
    s.nearest_over_tiles(points, k, t, outliers.threads, found, count);
    std::vector<double> spread(points.size(), 0.0);
    for (size_t r = 0; r < points.size(); ++r) {
      double sum = 0;
      int counted = 0;
      for (size_t j = 0; j < count[r]; ++j)
        if (found[r * k + j].index != index[r]) {
          sum += std::sqrt(found[r * k + j].d2);
          ++counted;
        }
      spread[r] = counted ? sum / counted : 0.0;
    }
    s.store.write(t, "spread", spread);
  }
  const double middle = s.median("spread", 0.0);
  for (size_t t = 0; t < s.tiles(); ++t)
    if (s.mine(t)) {
      std::vector<double> deviation = s.store.read<double>(t, "spread");
      for (double& d : deviation) d = std::abs(d - middle);
      s.store.write(t, "deviation", deviation);
    }
  const double mad = s.median("deviation", 0.0);
  const double cut = middle + outliers.threshold * std::max(mad, 1e-12 * std::max(middle, 1.0));
  // Each tile's outliers into its outlier.* columns; then, once every rank has written them,
  // the inliers renumbered among the inliers.
  size_t flagged = 0, emptied = s.tiles();
  for (size_t t = 0; t < s.tiles(); ++t)
    if (s.mine(t)) {
      const std::vector<double> spread = s.store.read<double>(t, "spread");
      const std::vector<uint64_t> index = s.store.read<uint64_t>(t, "index");
      const Points points = s.store.read<Vec3>(t, "position");
      std::vector<uint64_t> outlier_index;
      Points outlier_start;
      for (size_t r = 0; r < spread.size(); ++r)
        if (spread[r] > cut) {
          outlier_index.push_back(index[r]);
          outlier_start.push_back(points[r]);
        }
      if (outlier_index.size() == index.size()) emptied = std::min(emptied, t);
      s.store.write(t, "outlier.input", outlier_index);
      s.store.write(t, "outlier.start", outlier_start);
      flagged += outlier_index.size();
    }
  flagged = static_cast<size_t>(s.group.sum(static_cast<double>(flagged)));
  // Every rank learns of a tile left empty (the first, over the ranks) and stops with the same message.
  for (int r = 0; r < s.group.world_size(); ++r)
    emptied = std::min(emptied, static_cast<size_t>(s.group.sum(r == s.group.rank() ? static_cast<double>(emptied) : 0.0)));
  if (emptied < s.tiles())
    throw Error("outliers: every point of tile " + std::to_string(emptied) + " was flagged; use larger tiles");
  s.group.barrier();
  if (flagged > 0) {
    std::vector<uint64_t> every;
    for (size_t t = 0; t < s.tiles(); ++t) {
      const std::vector<uint64_t> theirs = s.store.read<uint64_t>(t, "outlier.input");
      every.insert(every.end(), theirs.begin(), theirs.end());
    }
    std::sort(every.begin(), every.end());
    for (size_t t = 0; t < s.tiles(); ++t)
      if (s.mine(t)) {
        const std::vector<double> spread = s.store.read<double>(t, "spread");
        const std::vector<uint64_t> index = s.store.read<uint64_t>(t, "index");
        const Points points = s.store.read<Vec3>(t, "position");
        std::vector<uint64_t> input, rank;
        Points kept;
        for (size_t r = 0; r < spread.size(); ++r)
          if (!(spread[r] > cut)) {
            input.push_back(index[r]);
            rank.push_back(index[r] - static_cast<uint64_t>(std::lower_bound(every.begin(), every.end(), index[r]) - every.begin()));
            kept.push_back(points[r]);
          }
        s.store.write(t, "input", input);
        s.store.write(t, "index", rank);
        s.store.write(t, "position", kept);
        s.store.write(t, "start", kept);
        s.write_box(t, kept);
      }
    s.group.barrier();
    s.read_boxes();
    s.points_total -= flagged;
    s.excluded = true;
  }
  return flagged;
}

void TiledFilter::run(ModelSet& models, const std::function<void(int, const TiledPassSummary&)>& on_pass,
                      const TileProgress& on_progress) {
  State& s = *state_;
  s.models = &models;
  const InferenceParams& params = s.params;
  check_pass_params(params);
  torch::set_num_threads(resolve_threads(params.threads));
  s.progress = on_progress;
  const size_t n = s.points_total;  // the inliers, where outliers were excluded
  PositionUpdateParams placing = params.update;
  placing.threads = params.threads;
  StageTimes& t = times_;
  const double threshold = feature_threshold(params, *s.models);
  const double map_radius_scale = s.models->classifier.config.height_map.radius_scale;
  NormalVotingParams voting = params.voting;
  voting.threads = params.threads;

  // --- one pass's normals: the columns spacing, score, feature, net_normal, ..., sharp, reported.
  SpacingBand band;
  double r_avg = 0;
  size_t features = 0;
  const auto typical_rows = [&](size_t tile) {
    const std::vector<double> spacing = s.store.read<double>(tile, "spacing");
    std::vector<uint8_t> typical(spacing.size());
    for (size_t r = 0; r < spacing.size(); ++r) typical[r] = band.holds(spacing[r]);
    return typical;
  };
  // The spacing column and the typical band of the points as they are now, and r_avg.
  const auto measure_spacing = [&] {
    const int k = params.spacing.k;
    if (params.spacing.k < 1) throw Error("average spacing: k must be at least 1");
    if (!(params.spacing.band >= 1)) throw Error("average spacing: band must be at least 1");
    if (n <= static_cast<size_t>(k))
      throw Error("the cloud has " + std::to_string(n) + " points; computing r_avg needs more than k = " + std::to_string(k));
    s.sweep("spacing", 0.0, [&](size_t tile, const LocalSet& local, double halo) {
      const KdTree tree(local.points);
      std::vector<double> reaches;
      const std::vector<double> d = point_spacings(local.points, tree, k, &local.core, params.threads, &reaches);
      return s.write_certified(tile, local, halo, reaches, "spacing", d);
    });
    band = spacing_band(s.median("spacing", 0.0), params.spacing.band);
    for (size_t tile = 0; tile < s.tiles(); ++tile)
      if (s.mine(tile)) {
        ExactSum sum, counted;
        for (const double d : s.store.read<double>(tile, "spacing"))
          if (band.holds(d)) {
            sum.add(d);
            counted.add(1);
          }
        s.write_sums(tile, "partial.spacing", {sum, counted});
      }
    s.group.barrier();
    const std::vector<double> spacing = s.total_sums("partial.spacing");
    r_avg = spacing[1] > 0 ? spacing[0] / spacing[1] : 0;
    if (!(r_avg > 0)) throw Error("all points of the cloud coincide; r_avg is 0");
    s.r_avg = r_avg;
  };
  const auto estimate = [&] {
    auto start = Clock::now();
    measure_spacing();
    t.spacing += since(start);

    const double map_reach = map_radius_scale * r_avg * (1 + kReachMargin);
    s.sweep("classify", map_reach, [&](size_t tile, const LocalSet& local, double) {
      const KdTree tree(local.points);
      const PassMaps maps(local.points, tree, r_avg, *s.models, params.threads);
      PassResult pass;
      classify_points(maps, *s.models, params, threshold, &local.core, pass, t);
      const std::vector<uint8_t> feature = local.core_values(pass.feature);
      s.store.write(tile, "score", local.core_values(pass.scores));
      s.store.write(tile, "feature", feature);
      ExactSum count;
      count.add(static_cast<double>(std::count(feature.begin(), feature.end(), 1)));
      s.write_sums(tile, "partial.features", {count});
      return 0.0;
    });
    features = static_cast<size_t>(s.total_sums("partial.features").at(0));

    const bool fallback = params.vote && params.no_rival_fallback;
    s.sweep("normals", map_reach + r_avg * (1 + kReachMargin), [&](size_t tile, const LocalSet& local, double) {
      const KdTree tree(local.points);
      const PassMaps maps(local.points, tree, r_avg, *s.models, params.threads);
      PassResult pass;
      pass.scores = local.column<float>(s.store, "score");
      pass.feature = local.column<uint8_t>(s.store, "feature");
      Normals plain;
      estimate_point_normals(local.points, tree, maps, *s.models, params, r_avg, &local.core, pass, plain, t);
      s.store.write(tile, "net_normal", local.core_values(pass.normals));
      s.store.write(tile, "secondary", local.core_values(pass.secondary));
      s.store.write(tile, "membership", local.core_values(pass.membership));
      if (fallback) s.store.write(tile, "plain", local.core_values(plain));
      return 0.0;
    });

    start = Clock::now();
    double plane_noise = 0;
    if (params.vote) {
      s.sweep("voting", voting.radius * r_avg * (1 + kReachMargin), [&](size_t tile, const LocalSet& local, double) {
        const KdTree tree(local.points);
        const Normals normals = local.column<Vec3>(s.store, "net_normal");
        std::vector<double> distances = plane_noise_distances(local.points, normals, tree, r_avg, voting, &local.core);
        const std::vector<uint8_t> typical = typical_rows(tile);
        for (size_t r = 0; r < distances.size(); ++r)
          if (!typical[r]) distances[r] = kNaN;
        s.store.write(tile, "plane_distance", distances);
        return 0.0;
      });
      plane_noise = kPlaneNoisePerMedian * s.median("plane_distance", 0.0);
    }
    t.voting += since(start);
    t.normals += since(start);
    const double vote_reach = params.vote ? std::max(voting.radius, voting.fit_radius) * r_avg * (1 + kReachMargin) : 0.0;
    s.sweep("voting", vote_reach, [&](size_t tile, const LocalSet& local, double) {
      const KdTree tree(local.points);
      PassResult pass;
      pass.normals = local.column<Vec3>(s.store, "net_normal");
      pass.feature = local.column<uint8_t>(s.store, "feature");
      pass.secondary = local.column<Vec3>(s.store, "secondary");
      pass.membership = local.column<float>(s.store, "membership", 1.0f);
      const Normals plain = fallback ? local.column<Vec3>(s.store, "plain") : Normals{};
      vote_point_normals(local.points, tree, r_avg, plane_noise, params, &local.core, plain, pass, t);
      s.store.write(tile, "sharp", local.core_values(pass.sharp));
      s.store.write(tile, "reported", local.core_values(pass.normals));
      return 0.0;
    });
  };

  // --- σ̂ of the input about its surface (adaptive filtering's scale).
  const auto noise_at_one_scale = [&](int k) {
    SurfaceNoiseParams noise_params;
    noise_params.threads = params.threads;
    noise_params.k = k;
    if (n <= static_cast<size_t>(noise_params.k))
      throw Error("surface noise: the cloud has " + std::to_string(n) + " points; k = " + std::to_string(noise_params.k) +
                  " neighbours need more");
    const size_t stride = surface_noise_stride(n, noise_params);
    double sigma = 0;
    for (int refinement = 0; refinement <= noise_params.refinements; ++refinement) {
      if (refinement > 0 && !(sigma > 0)) break;
      const double height = refinement == 0 ? 0.0 : noise_params.height_span * sigma;
      s.sweep("noise", 0.0, [&](size_t tile, const LocalSet& local, double halo) {
        const std::vector<uint8_t> typical = typical_rows(tile);
        std::vector<size_t> rows;
        for (size_t r = 0; r < local.core.size(); ++r)
          if (local.index[local.core[r]] % stride == 0 && typical[r]) rows.push_back(local.core[r]);
        const KdTree tree(local.points);
        std::vector<double> reaches;
        std::vector<double> samples = surface_noise_samples(local.points, tree, rows, noise_params, height, &reaches);
        for (double& v : samples)
          if (!(v >= 0)) v = kNaN;
        return s.write_certified(tile, local, halo, reaches, "surface_sample", samples);
      });
      const double middle = s.median("surface_sample", kNaN);
      sigma = std::isnan(middle) ? 0.0 : surface_noise_from_median(middle, noise_params.k);
    }
    return sigma;
  };
  const auto surface_noise = [&] {
    const SurfaceNoiseParams scales;
    const double coarse = noise_at_one_scale(scales.k);
    return scales.fine_k > 0 ? combine_noise_scales(coarse, noise_at_one_scale(scales.fine_k), r_avg, scales) : coarse;
  };

  // --- the position update, its caps, and the RMS moves.
  const auto update = [&](double noise, int update_k, bool adaptive, double& moved, double& travelled) {
    PositionUpdateParams update_params = params.update;
    update_params.threads = params.threads;
    update_params.k = update_k;
    const int k = update_params.k;
    if (k < 1 || n <= static_cast<size_t>(k))
      throw Error("position update: the cloud has " + std::to_string(n) + " points; k = " + std::to_string(k) +
                  " neighbours need more");
    const size_t kk = static_cast<size_t>(k);
    // The distance from each local point to its k-th table neighbour (∞ for a spare slot).
    const auto reaches = [&](const LocalSet& local, const std::vector<uint32_t>& table) {
      std::vector<double> reach(local.points.size());
      for (size_t i = 0; i < reach.size(); ++i) {
        const size_t last = table[i * kk + kk - 1];
        reach[i] = last == i ? kInfinity : (local.points[last] - local.points[i]).norm();
      }
      return reach;
    };
    NormalNoise sheet;
    if (update_params.sheet_scale > 0) {
      s.sweep("sheet noise", 0.0, [&](size_t tile, const LocalSet& local, double halo) {
        const std::vector<uint32_t> table = nearest_neighbor_table(local.points, k, params.threads);
        const std::vector<double> reach = local.core_values(reaches(local, table));
        size_t stragglers = 0;
        const double needed = certified_reach(reach, halo, &stragglers);
        if (needed > halo && !local.complete) return needed;
        s.count_stragglers(local.complete ? 0 : stragglers);
        const Normals sharp = local.column<Vec3>(s.store, "sharp");
        const NormalNoiseSamples samples = normal_noise_samples(local.points, sharp, table, k, &local.core, params.threads);
        const std::vector<uint8_t> typical = typical_rows(tile);
        std::vector<double> offsets = samples.offsets;
        ExactSum spacing, counted;
        for (size_t r = 0; r < offsets.size(); ++r) {
          if (typical[r]) {
            spacing.add(samples.spacings[r]);
            counted.add(1);
          } else {
            offsets[r] = kNaN;
          }
        }
        s.store.write(tile, "offset", offsets);
        s.write_sums(tile, "partial.sheet", {spacing, counted});
        return needed;
      });
      const std::vector<double> spacing = s.total_sums("partial.sheet");
      if (spacing.at(1) > 0)
        sheet = {s.median("offset", 0.0) / kMedianOffsetPerSigma, spacing[0] / spacing[1]};
    }
    const double cap = adaptive ? params.max_shift * noise : kInfinity;
    const int hops = std::max(0, update_params.iterations);
    s.sweep("update", 0.0, [&](size_t tile, const LocalSet& local, double halo) {
      const std::vector<uint32_t> table = nearest_neighbor_table(local.points, k, params.threads);
      if (!local.complete) {
        // A point's position after j updates is right when it and all its table neighbours
        // were right after j − 1, and its table is the whole cloud's: its k-th neighbour lies
        // nearer than the halo's edge.
        // After the first update a point is right where its table is; each further update
        // asks the same of its neighbours. Stragglers (certified_reach) are taken as right.
        const std::vector<double> reach = reaches(local, table);
        const double needed = certified_reach(local.core_values(reach), kInfinity, nullptr);
        std::vector<uint8_t> right(local.points.size()), next;
        for (size_t i = 0; i < right.size(); ++i) {
          const Box& box = s.boxes[tile];
          const double inside = halo - std::sqrt(squared_distance_to_box(local.points[i], box.lower, box.upper));
          // A straggler only where the halo can show it is one: its neighbours beyond `needed`
          // and the halo reaching further than that around it.
          right[i] = reach[i] < inside || (reach[i] > needed && inside > needed);
        }
        for (int hop = 1; hop < hops; ++hop) {
          next = right;
          for (size_t i = 0; i < right.size(); ++i)
            for (size_t slot = 0; slot < kk && next[i]; ++slot) next[i] = right[table[i * kk + slot]];
          right.swap(next);
        }
        // Too narrow: first ask for hops + 1 typical reaches (a hop reaches about the median
        // k-th neighbour, and the last hop's tables one more), which sweep() widens by a
        // quarter; after that, for a halo wider by half each time.
        std::vector<double> core_reach = local.core_values(reach);
        const auto middle = core_reach.begin() + static_cast<std::ptrdiff_t>(core_reach.size() / 2);
        std::nth_element(core_reach.begin(), middle, core_reach.end());
        const double guess = std::max(*middle, s.r_avg) * (hops + 1);  // never 0, even on coincident points
        for (const size_t i : local.core)
          if (!right[i]) return halo < guess ? guess : halo * 1.2;
        // It fits. The next pass first tries what this one needed, with a margin for the moves:
        // the farthest point (from the core's box) of the core's dependency cone, plus its reach.
        std::vector<uint8_t> cone(local.points.size(), 0), wider;
        for (const size_t i : local.core) cone[i] = 1;
        for (int hop = 1; hop < hops; ++hop) {
          wider = cone;
          for (size_t i = 0; i < cone.size(); ++i)
            if (cone[i])
              for (size_t slot = 0; slot < kk; ++slot) wider[table[i * kk + slot]] = 1;
          cone.swap(wider);
        }
        double cone_reach = 0;
        for (size_t i = 0; i < cone.size(); ++i)
          if (cone[i] && reach[i] <= needed) {
            const Box& box = s.boxes[tile];
            cone_reach = std::max(cone_reach, std::sqrt(squared_distance_to_box(local.points[i], box.lower, box.upper)) + reach[i]);
          }
        s.next_halo = kNextPassMargin * cone_reach;
      }
      Points points = local.points;
      const Normals sharp = local.column<Vec3>(s.store, "sharp");
      update_positions_given_noise(points, sharp, table, sheet, update_params);
      Points moved_points = local.core_values(points);
      const Points before = local.core_values(local.points);
      const Points start = s.store.read<Vec3>(tile, "start");
      const std::vector<uint8_t> typical = typical_rows(tile);
      ExactSum moved_sum, travelled_sum, counted;
      for (size_t r = 0; r < moved_points.size(); ++r) {
        const Vec3 d = moved_points[r] - start[r];
        const double length = d.norm();
        if (length > cap) moved_points[r] = start[r] + d * (cap / length);
        if (typical[r]) {
          moved_sum.add((moved_points[r] - before[r]).squaredNorm());
          travelled_sum.add((moved_points[r] - start[r]).squaredNorm());
          counted.add(1);
        }
      }
      s.store.write(tile, "position.next", moved_points);
      s.write_sums(tile, "partial.moves", {moved_sum, travelled_sum, counted});
      return 0.0;
    });
    const std::vector<double> moves = s.total_sums("partial.moves");
    moved = moves.at(2) > 0 ? std::sqrt(moves[0] / moves[2]) : 0.0;
    const double from_input = moves.at(2) > 0 ? std::sqrt(moves[1] / moves[2]) : 0.0;
    travelled = 0;
    const double budget = params.total_shift * noise;
    const bool scale = adaptive && params.total_shift > 0 && from_input > budget;
    if (scale) travelled = from_input;
    for (size_t tile = 0; tile < s.tiles(); ++tile)
      if (s.mine(tile)) {
        if (scale) {
          Points points = s.store.read<Vec3>(tile, "position.next");
          const Points start = s.store.read<Vec3>(tile, "start");
          const double factor = budget / from_input;
          for (size_t r = 0; r < points.size(); ++r) points[r] = start[r] + (points[r] - start[r]) * factor;
          s.store.write(tile, "position.next", points);
        }
        s.store.rename(tile, "position.next", "position");
        s.write_box(tile, s.store.read<Vec3>(tile, "position"));
      }
    s.group.barrier();
    s.read_boxes();
  };

  const int passes = params.move_points ? params.iterations : 1;
  const bool adaptive = params.move_points && params.adaptive;
  s.planned = params.move_points ? passes + 1 : 1;
  double noise = 0;
  int update_k = params.update.k;
  TiledPassSummary summary;
  for (int iteration = 1; iteration <= passes; ++iteration) {
    s.pass = iteration;
    s.stragglers = 0;
    estimate();
    summary = {r_avg, 0.0, 0.0, points_, features, 0, 0, ""};
    if (params.move_points) {
      const auto begin = Clock::now();
      if (adaptive && iteration == 1) {
        noise = surface_noise();
        update_k = noise_adapted_update_k(params, noise, r_avg);
      }
      double travelled = 0;
      update(noise, update_k, adaptive, summary.moved, travelled);
      summary.noise = noise;
      summary.update_k = update_k;
      if (adaptive) summary.stopped = adaptive_stop_reason(params, iteration, passes, summary.moved, travelled, noise);
      t.update += since(begin);
    }
    summary.stragglers = s.stragglers;
    summary.largest_tile = s.max_over_ranks(s.largest_local);
    s.largest_local = 0;
    if (s.excluded && on_pass) s.place_outliers(false, placing);  // as this pass leaves them, for the callback
    if (on_pass) on_pass(iteration, summary);
    if (!summary.stopped.empty()) {
      s.planned = iteration + 1;
      break;
    }
  }
  if (params.move_points) {
    s.pass = s.planned;
    estimate();
  }
  if (s.excluded && (params.move_points || !on_pass)) s.place_outliers(params.move_points, placing);
}

namespace {

// The MST orientation runs on parts of at most this many points, each with its halo: CGAL's
// tree takes some 1.4 KiB per point (270 MiB for 200,000 points), which a whole tile of
// 500,000 would make the run's peak.
constexpr size_t kOrientPartPoints = 100000;

}  // namespace

size_t TiledFilter::orient_by_tree(int k) {
  State& s = *state_;
  OrientParams orient;
  orient.method = "mst";
  orient.k = k;
  const double halo = 8 * s.r_avg, h2 = halo * halo;
  s.pass = s.planned;
  s.sweep("orienting", halo, [&](size_t tile, const LocalSet& local, double) {
    const Normals reported = local.column<Vec3>(s.store, "reported");
    std::vector<long> core_row(local.points.size(), -1);
    for (size_t r = 0; r < local.core.size(); ++r) core_row[local.core[r]] = static_cast<long>(r);
    TileParams split;
    split.max_points = kOrientPartPoints;
    const std::vector<Tile> parts = make_tiles(local.core_values(local.points), split);
    std::vector<uint32_t> part_of(local.core.size()), seam_tile, seam_row, seam_part;
    Normals oriented(local.core.size()), seam_normal;
    std::vector<double> tops;
    ExactSum left;
    for (size_t p = 0; p < parts.size(); ++p) {
      Box box;
      for (const size_t r : parts[p].core) {
        box.add(local.points[local.core[r]]);
        part_of[r] = static_cast<uint32_t>(p);
      }
      tops.push_back(box.upper.z());
      std::vector<size_t> members;
      for (size_t i = 0; i < local.points.size(); ++i)
        if (squared_distance_to_box(local.points[i], box.lower, box.upper) <= h2) members.push_back(i);
      Points points(members.size());
      Normals normals(members.size());
      for (size_t m = 0; m < members.size(); ++m) {
        points[m] = local.points[members[m]];
        normals[m] = reported[members[m]];
      }
      left.add(static_cast<double>(orient_normals(points, normals, orient)));
      for (size_t m = 0; m < members.size(); ++m) {
        const size_t i = members[m];
        if (core_row[i] >= 0 && part_of[static_cast<size_t>(core_row[i])] == p) {
          oriented[static_cast<size_t>(core_row[i])] = normals[m];
        } else {
          seam_tile.push_back(local.source[i].first);
          seam_row.push_back(local.source[i].second);
          seam_part.push_back(static_cast<uint32_t>(p));
          seam_normal.push_back(normals[m]);
        }
      }
    }
    s.store.write(tile, "oriented", oriented);
    s.store.write(tile, "part", part_of);
    s.store.write(tile, "part.top", tops);
    s.store.write(tile, "seam.tile", seam_tile);
    s.store.write(tile, "seam.row", seam_row);
    s.store.write(tile, "seam.part", seam_part);
    s.store.write(tile, "seam.normal", seam_normal);
    s.write_sums(tile, "partial.orient", {left});
    return 0.0;
  });
  if (!s.group.is_main()) return 0;  // rank 0 alone turns the parts and writes the output
  // The parts of every tile are the nodes: tile t's part p is node first[t] + p.
  const size_t count = s.tiles();
  std::vector<size_t> first(count + 1, 0);
  std::vector<double> top;
  for (size_t t = 0; t < count; ++t) {
    const std::vector<double> tops = s.store.read<double>(t, "part.top");
    first[t + 1] = first[t] + tops.size();
    top.insert(top.end(), tops.begin(), tops.end());
  }
  const size_t nodes = first[count];
  // Agreement between two parts: the sum of n·n' over the points one's halo shares with the
  // other's core (positive: the same orientation).
  std::vector<std::vector<double>> agree(nodes, std::vector<double>(nodes, 0.0));
  for (size_t t = 0; t < count; ++t) {
    const std::vector<uint32_t> tiles = s.store.read<uint32_t>(t, "seam.tile"), rows = s.store.read<uint32_t>(t, "seam.row"),
                                parts = s.store.read<uint32_t>(t, "seam.part");
    const Normals normals = s.store.read<Vec3>(t, "seam.normal");
    std::map<uint32_t, std::vector<size_t>> by_tile;
    for (size_t j = 0; j < tiles.size(); ++j) by_tile[tiles[j]].push_back(j);
    for (const auto& [u, entries] : by_tile) {
      const Normals theirs = s.store.read<Vec3>(u, "oriented");  // one tile's at a time
      const std::vector<uint32_t> their_part = s.store.read<uint32_t>(u, "part");
      for (const size_t j : entries) {
        const size_t self = first[t] + parts[j], other = first[u] + their_part.at(rows[j]);
        if (self == other) continue;
        const double dot = normals[j].dot(theirs.at(rows[j]));
        agree[self][other] += dot;
        agree[other][self] += dot;
      }
    }
  }
  // Prim's maximum spanning tree over |agreement|, from the part that reaches highest.
  const size_t root = static_cast<size_t>(std::max_element(top.begin(), top.end()) - top.begin());
  s.part_first = first;
  s.turns.assign(nodes, 1.0);
  std::vector<uint8_t> reached(nodes, 0);
  std::vector<double> best(nodes, 0.0);
  std::vector<size_t> parent(nodes, nodes);
  size_t at = root;
  for (size_t step = 0; step < nodes; ++step) {
    reached[at] = 1;
    if (parent[at] < nodes) s.turns[at] = agree[parent[at]][at] < 0 ? -s.turns[parent[at]] : s.turns[parent[at]];
    for (size_t u = 0; u < nodes; ++u)
      if (!reached[u] && std::abs(agree[at][u]) > best[u]) {
        best[u] = std::abs(agree[at][u]);
        parent[u] = at;
      }
    size_t next = nodes;
    for (size_t u = 0; u < nodes; ++u)
      if (!reached[u] && best[u] > 0 && (next == nodes || best[u] > best[next])) next = u;
    if (next == nodes) break;  // the rest shares no seam with what is reached: each keeps its own trees
    at = next;
  }
  if (s.excluded) {  // each outlier as its nearest inlier is turned
    std::map<uint32_t, std::vector<std::pair<size_t, size_t>>> by_tile;  // near tile → (tile, outlier row)
    std::vector<Normals> oriented(count);
    for (size_t t = 0; t < count; ++t) {
      const std::vector<uint32_t> near_tile = s.store.read<uint32_t>(t, "outlier.near_tile");
      oriented[t].assign(near_tile.size(), Vec3::UnitZ());
      for (size_t r = 0; r < near_tile.size(); ++r) by_tile[near_tile[r]].emplace_back(t, r);
    }
    std::map<size_t, std::vector<uint32_t>> near_rows;
    for (size_t t = 0; t < count; ++t)
      if (!oriented[t].empty()) near_rows[t] = s.store.read<uint32_t>(t, "outlier.near_row");
    for (const auto& [u, entries] : by_tile) {
      const Normals theirs = s.store.read<Vec3>(u, "oriented");
      const std::vector<uint32_t> their_part = s.store.read<uint32_t>(u, "part");
      for (const auto& [t, r] : entries) {
        const uint32_t row = near_rows[t].at(r);
        oriented[t][r] = s.turns[first[u] + their_part.at(row)] * theirs.at(row);
      }
    }
    for (size_t t = 0; t < count; ++t) s.store.write(t, "outlier.oriented", oriented[t]);
  }
  return static_cast<size_t>(s.total_sums("partial.orient").at(0));
}

void TiledFilter::read_rows(size_t first, size_t count, Points& points, Normals& normals, std::vector<float>& scores,
                            std::vector<uint8_t>& feature, std::vector<uint8_t>* outlier) const {
  const State& s = *state_;
  if (first + count > points_) throw Error("tiles: rows past the end of the cloud");
  points.assign(count, Vec3::Zero());
  normals.assign(count, Vec3::UnitZ());
  scores.assign(count, 0.0f);
  feature.assign(count, 0);
  if (outlier) outlier->assign(count, 0);
  const char* input_column = s.excluded ? "input" : "index";  // the inliers' input indices
  // Each tile's rows are in input order, so consecutive calls go on from where the last one
  // stopped in every tile: the whole output reads each column once.
  if (s.cursor.size() != s.tiles() || first != s.next_first) {
    s.cursor.assign(s.tiles(), 0);
    for (size_t t = 0; t < s.tiles(); ++t) {
      const std::vector<uint64_t> index = s.store.read<uint64_t>(t, input_column);
      s.cursor[t] = static_cast<size_t>(std::lower_bound(index.begin(), index.end(), first) - index.begin());
    }
  }
  s.next_first = first + count;
  constexpr size_t kBlock = 1 << 16;
  const bool turned = !s.turns.empty();
  for (size_t t = 0; t < s.tiles(); ++t) {
    std::vector<uint64_t> index;
    for (size_t at = s.cursor[t];;) {
      const std::vector<uint64_t> block = s.store.read_range<uint64_t>(t, input_column, at, kBlock);
      size_t used = 0;
      while (used < block.size() && block[used] < first + count) ++used;
      index.insert(index.end(), block.begin(), block.begin() + static_cast<std::ptrdiff_t>(used));
      at += used;
      if (used < block.size() || block.size() < kBlock) break;
    }
    if (index.empty()) continue;
    const size_t from = s.cursor[t], rows = index.size();
    const Points position = s.store.read_range<Vec3>(t, "position", from, rows);
    const Normals reported = s.store.read_range<Vec3>(t, turned ? "oriented" : "reported", from, rows);
    const std::vector<uint32_t> part = turned ? s.store.read_range<uint32_t>(t, "part", from, rows) : std::vector<uint32_t>{};
    const std::vector<float> score = s.store.read_range<float>(t, "score", from, rows);
    const std::vector<uint8_t> flag = s.store.read_range<uint8_t>(t, "feature", from, rows);
    for (size_t r = 0; r < rows; ++r) {
      const size_t i = index[r] - first;
      points[i] = position.at(r);
      normals[i] = turned ? s.turns[s.part_first[t] + part.at(r)] * reported.at(r) : reported.at(r);
      scores[i] = score.at(r);
      feature[i] = flag.at(r);
    }
    s.cursor[t] = from + rows;
  }
  if (!s.excluded) return;
  if (s.outlier_inputs.size() != s.tiles()) {  // fixed once the outliers are excluded: read once
    s.outlier_inputs.resize(s.tiles());
    for (size_t t = 0; t < s.tiles(); ++t) s.outlier_inputs[t] = s.store.read<uint64_t>(t, "outlier.input");
  }
  for (size_t t = 0; t < s.tiles(); ++t) {
    const std::vector<uint64_t>& index = s.outlier_inputs[t];
    const auto begin = std::lower_bound(index.begin(), index.end(), first);
    const auto end = std::lower_bound(begin, index.end(), first + count);
    if (begin == end) continue;
    const size_t from = static_cast<size_t>(begin - index.begin()), rows = static_cast<size_t>(end - begin);
    const Points position = s.store.read_range<Vec3>(t, "outlier.position", from, rows);
    const Normals normal = s.store.read_range<Vec3>(t, turned ? "outlier.oriented" : "outlier.normal", from, rows);
    for (size_t r = 0; r < rows; ++r) {
      const size_t i = index[from + r] - first;
      points[i] = position.at(r);
      normals[i] = normal.at(r);
      if (outlier) (*outlier)[i] = 1;
    }
  }
}

}  // namespace dfnf
