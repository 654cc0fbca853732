#pragma once
/// \file
/// The exact k-th smallest of values spread over several holders (the ranks of a tiled run, or
/// one process), found without gathering them: a bisection over the 64-bit keys of the values,
/// each step asking for one count, how many values have a key at most some K. A rank answers
/// with its own count summed over the ranks (an allreduce), so every rank takes the same steps
/// and ends with the same value, equal to what std::nth_element gives on all values together.
/// 64 steps at most, each one pass over the local values.
#include <cstdint>
#include <functional>
#include <vector>

namespace dfnf {

/// A key per double whose unsigned order is the values' order (−0 before +0); NaN has none.
uint64_t ordered_key(double value);
double value_of_key(uint64_t key);

/// How many values have ordered_key(v) ≤ key, over every holder.
using CountAtMost = std::function<uint64_t(uint64_t key)>;

/// The k-th smallest value (k from 0) of the `total` values that `count_at_most` counts.
/// Throws dfnf::Error if k ≥ total.
double kth_smallest(uint64_t k, uint64_t total, const CountAtMost& count_at_most);

/// The same over one vector (NaN values are ignored), for a single process; throws dfnf::Error
/// if k is not below the count of non-NaN values.
double kth_smallest(const std::vector<double>& values, uint64_t k);

/// How many of `values` (NaN excluded) have a key at most `key`: one holder's share of a count.
uint64_t count_at_most(const std::vector<double>& values, uint64_t key);

}  // namespace dfnf
