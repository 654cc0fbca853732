#include "core/global_quantile.h"

#include <cmath>
#include <cstring>
#include <string>

#include "core/error.h"

namespace dfnf {

uint64_t ordered_key(double value) {
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  // Negative values: flip every bit (a larger magnitude sorts first); others: set the sign bit.
  return (bits >> 63) ? ~bits : bits | (uint64_t{1} << 63);
}

double value_of_key(uint64_t key) {
  const uint64_t bits = (key >> 63) ? key & ~(uint64_t{1} << 63) : ~key;
  double value = 0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

double kth_smallest(uint64_t k, uint64_t total, const CountAtMost& count_at_most) {
  if (k >= total)
    throw Error("k-th smallest: k = " + std::to_string(k) + " of " + std::to_string(total) + " values");
  // The smallest key K with count(K) > k is the key of the k-th smallest value.
  uint64_t low = 0, high = ~uint64_t{0};
  while (low < high) {
    const uint64_t middle = low + (high - low) / 2;
    if (count_at_most(middle) > k)
      high = middle;
    else
      low = middle + 1;
  }
  return value_of_key(low);
}

uint64_t count_at_most(const std::vector<double>& values, uint64_t key) {
  uint64_t count = 0;
  for (const double v : values)
    if (!std::isnan(v) && ordered_key(v) <= key) ++count;
  return count;
}

double kth_smallest(const std::vector<double>& values, uint64_t k) {
  uint64_t total = 0;
  for (const double v : values) total += !std::isnan(v);
  return kth_smallest(k, total, [&](uint64_t key) { return count_at_most(values, key); });
}

}  // namespace dfnf
