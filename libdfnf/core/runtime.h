#pragma once
/// \file
/// Process start-up settings that every dfnf binary applies first thing in main().
#include <string>

namespace dfnf {

/// Keeps glibc from returning large buffers to the kernel on every free. Without this,
/// LibTorch runs several times slower (every activation buffer is re-faulted page by page;
/// docs/platform.md). Call before any tensor or large buffer exists.
void tune_allocator();

/// Which BLAS serves sgemm_ in this process: "OpenBLAS 0.3.21 ... (path)",
/// "reference BLAS (/usr/lib/.../libblas.so.3)", or "none loaded". Found from the loaded
/// libraries, so it reports what is live, not what is installed.
std::string describe_live_blas();

/// True when the live BLAS is the slow reference implementation.
bool live_blas_is_reference();

}  // namespace dfnf
