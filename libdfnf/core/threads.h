#pragma once
/// \file
/// Thread-count policy shared by every parallel loop: 0 means "all cores". Results never
/// depend on the count, because each parallel item writes only its own output slot.

namespace dfnf {

/// Returns the number of threads to use: `requested` if > 0, else the number of cores.
/// Throws dfnf::Error if `requested` is negative.
int resolve_threads(int requested);

}  // namespace dfnf
