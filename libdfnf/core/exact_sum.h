#pragma once
/// \file
/// A sum of doubles without rounding error (Shewchuk's non-overlapping partials, as Python's
/// math.fsum): value() is the exact sum rounded once, so it does not depend on the order of the
/// terms, nor on how they were split into sums that were then merged. dfnf's cloud-wide sums
/// (r_avg, the update's spacing ρ, the RMS moves) use it, so that a cloud held in tiles, each
/// summing its own points, gets the same bits as the whole cloud summed in index order.
#include <vector>

namespace dfnf {

class ExactSum {
 public:
  void add(double x);
  void add(const ExactSum& other);
  /// The exact sum, correctly rounded (ties to even); 0 for no terms. Infinite or NaN terms
  /// give an infinite or NaN value (not exact).
  double value() const;
  /// The partials, for moving a sum between processes; from_partials() restores it.
  const std::vector<double>& partials() const { return partials_; }
  static ExactSum from_partials(const std::vector<double>& partials);

 private:
  std::vector<double> partials_;  // non-overlapping, increasing magnitude
  double special_ = 0;            // the plain sum of non-finite terms
};

}  // namespace dfnf
