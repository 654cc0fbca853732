#pragma once
/// \file
/// Synthetic corruption of a clean cloud: isotropic or range Gaussian noise and a random rotation.
#include <cstdint>

#include "core/types.h"

namespace dfnf {

/// Returns points + N(0, σ²I) with σ = `sigma`, the same for the same seed.
/// The paper's levels are σ = 0.5, 1, 1.5, 2 % of the bounding-box diagonal.
/// Throws dfnf::Error if σ is negative or not finite.
Points add_gaussian_noise(const Points& points, double sigma, uint64_t seed);

/// Returns points[i] + N(0, σ²)·directions[i]: range noise along each point's line of sight
/// (unit `directions`, one per point), the same for the same seed. Throws dfnf::Error if σ is
/// negative or not finite, or the sizes differ.
Points add_range_noise(const Points& points, const Normals& directions, double sigma, uint64_t seed);

/// A rotation drawn uniformly from SO(3) (a normalized 4-D Gaussian quaternion).
Mat3 random_rotation(uint64_t seed);

/// p ↦ R p for every point (or normal).
Points rotate(const Points& points, const Mat3& rotation);

}  // namespace dfnf
