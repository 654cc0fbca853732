#include "core/exact_sum.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace dfnf;

TEST_CASE("an exact sum rounds once, whatever the order or the split", "[core]") {
  const auto sum_of = [](const std::vector<double>& values) {
    ExactSum sum;
    for (const double v : values) sum.add(v);
    return sum;
  };
  // Cases whose plain sum rounds away the small terms or cancels wrongly (as Python's math.fsum).
  CHECK(sum_of({1e-16, 1, 1e16}).value() == 1.0000000000000002e16);
  CHECK(sum_of(std::vector<double>(10, 0.1)).value() == 1.0);
  CHECK(sum_of({1e100, 1.0, -1e100, 1e-100, 1e50, -1.0, -1e50}).value() == 1e-100);
  CHECK(sum_of({}).value() == 0.0);
  double plain = 0;
  for (int i = 0; i < 10; ++i) plain += 0.1;
  CHECK(plain != 1.0);  // the case is one that a plain sum gets wrong

  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 30);
  std::vector<double> values;
  for (int i = 0; i < 5000; ++i) values.push_back(std::ldexp(mantissa(random), exponent(random)));
  const double forward = sum_of(values).value();
  std::vector<double> reversed(values.rbegin(), values.rend());
  CHECK(sum_of(reversed).value() == forward);
  std::shuffle(values.begin(), values.end(), random);
  ExactSum merged;
  for (size_t part = 0; part < 3; ++part) {
    ExactSum piece;
    for (size_t i = part; i < values.size(); i += 3) piece.add(values[i]);
    merged.add(ExactSum::from_partials(piece.partials()));
  }
  CHECK(merged.value() == forward);
  ExactSum twice = sum_of({0.1, 0.2});
  twice.add(twice);
  CHECK(twice.value() == sum_of({0.1, 0.2, 0.1, 0.2}).value());
}
