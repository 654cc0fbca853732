#include "core/exact_sum.h"

#include <cmath>

namespace dfnf {

void ExactSum::add(double x) {
  if (!std::isfinite(x)) {
    special_ += x;
    return;
  }
  size_t kept = 0;
  for (double y : partials_) {
    if (std::abs(x) < std::abs(y)) std::swap(x, y);
    const double high = x + y;
    const double low = y - (high - x);
    if (low != 0) partials_[kept++] = low;
    x = high;
  }
  partials_.resize(kept);
  if (x != 0) partials_.push_back(x);
}

void ExactSum::add(const ExactSum& other) {
  const ExactSum copy = other;  // other may be *this
  for (const double p : copy.partials_) add(p);
  special_ += copy.special_;
}

ExactSum ExactSum::from_partials(const std::vector<double>& partials) {
  ExactSum sum;
  for (const double p : partials) sum.add(p);
  return sum;
}

double ExactSum::value() const {
  if (special_ != 0 || std::isnan(special_)) return special_;
  if (partials_.empty()) return 0;
  // From the largest partial down, until the rest no longer changes the rounded sum.
  size_t j = partials_.size() - 1;
  double high = partials_[j], low = 0;
  while (j > 0) {
    --j;
    const double x = high, y = partials_[j];
    high = x + y;
    low = y - (high - x);
    if (low != 0) break;
  }
  // Half-way cases: round to even by what lies below.
  if (j > 0 && ((low < 0 && partials_[j - 1] < 0) || (low > 0 && partials_[j - 1] > 0))) {
    const double y = low * 2, x = high + y;
    if (y == x - high) high = x;
  }
  return high;
}

}  // namespace dfnf
