#include "core/global_quantile.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.h"

using namespace dfnf;

TEST_CASE("ordered keys sort doubles as their values", "[core]") {
  const std::vector<double> sorted{-std::numeric_limits<double>::infinity(), -1e300, -2.5, -1e-310, -0.0, 0.0, 1e-310,
                                   3.0, 1e300, std::numeric_limits<double>::infinity()};
  for (size_t i = 0; i < sorted.size(); ++i) {
    CHECK(std::signbit(value_of_key(ordered_key(sorted[i]))) == std::signbit(sorted[i]));
    CHECK(value_of_key(ordered_key(sorted[i])) == sorted[i]);
    if (i > 0) CHECK(ordered_key(sorted[i - 1]) < ordered_key(sorted[i]));
  }
}

TEST_CASE("the k-th smallest over three holders equals nth_element over all values", "[core]") {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 3.0);
  std::vector<std::vector<double>> holders(3);
  std::vector<double> all;
  for (int i = 0; i < 2001; ++i) {
    const double v = i % 7 == 0 ? std::round(normal(rng)) : normal(rng);  // repeated values too
    holders[static_cast<size_t>(i) % 3].push_back(v);
    all.push_back(v);
  }
  // Each holder counts its own values; the sum over holders stands for an allreduce.
  const CountAtMost over_holders = [&](uint64_t key) {
    uint64_t sum = 0;
    for (const auto& h : holders) sum += count_at_most(h, key);
    return sum;
  };
  for (const uint64_t k : {uint64_t{0}, uint64_t{1}, uint64_t{1000}, uint64_t{1999}, uint64_t{2000}}) {
    std::vector<double> copy = all;
    std::nth_element(copy.begin(), copy.begin() + static_cast<std::ptrdiff_t>(k), copy.end());
    CHECK(kth_smallest(k, all.size(), over_holders) == copy[k]);
    CHECK(kth_smallest(all, k) == copy[k]);
  }
  REQUIRE_THROWS_AS(kth_smallest(2001, all.size(), over_holders), Error);
  CHECK(kth_smallest({std::nan(""), 2.0, 1.0}, 1) == 2.0);  // NaN is no value
}
