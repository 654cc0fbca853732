#pragma once
/// \file
/// Thread-count policy shared by every parallel loop: 0 means "all cores". Results never
/// depend on the count, because each parallel item writes only its own output slot.

namespace dfnf {

/// Returns the number of threads to use: `requested` if > 0, else the number of cores.
/// Throws dfnf::Error if `requested` is negative.
int resolve_threads(int requested);

/// A user's thread count, capped at the number of cores: more threads than cores only add
/// contention (1000 threads ran 17x slower than 2 on a 2-core machine). Logs a warning when it
/// caps. 0 (all cores) and negative values (errors for resolve_threads) pass unchanged.
int cap_threads(int requested);

}  // namespace dfnf
