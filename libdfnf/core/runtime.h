#pragma once
/// \file
/// Process start-up settings that every dfnf binary applies first thing in main().
#include <string>

namespace dfnf {

/// Keeps glibc from returning large buffers to the kernel on every free. Without this,
/// LibTorch runs several times slower (every activation buffer is re-faulted page by page;
/// docs/platform.md). Call before any tensor or large buffer exists.
void tune_allocator();

/// Hands the heap's free pages back to the kernel (malloc_trim). tune_allocator keeps them, so
/// a process's resident memory is its heap's high-water mark; a run that works on one part at
/// a time (a tile) calls this between parts, so that the parts' differing sizes do not
/// fragment the heap into more than the largest part needs.
void release_free_memory();

/// A field of /proc/self/status in MiB ("VmHWM": the peak resident set so far, "VmRSS": the
/// current one); −1 where the field cannot be read.
double process_status_mib(const std::string& field);

/// Which BLAS serves sgemm_ in this process: "OpenBLAS 0.3.21 ... (path)",
/// "reference BLAS (/usr/lib/.../libblas.so.3)", or "none loaded". Found from the loaded
/// libraries, so it reports what is live, not what is installed.
std::string describe_live_blas();

/// True when the live BLAS is the slow reference implementation.
bool live_blas_is_reference();

/// The smallest address-space limit (`ulimit -v`) under which a binary that links LibTorch
/// fails cleanly: below it, OpenBLAS's thread buffers (128 MiB each) can fail to map, and
/// OpenBLAS then retries for ever at 100 % CPU (measured: a 5,000-point dfnf-infer run hangs
/// at 950,000 KiB and reports "not enough memory" at 1,000,000 KiB; docs/reliability.md).
constexpr unsigned long long kMinAddressSpaceKiB = 1000000;

/// "" when the process may map at least `min_kib` KiB (no RLIMIT_AS, or one at least that
/// high); otherwise a message for `program` naming the limit and what to do instead.
std::string address_space_shortfall(const std::string& program, unsigned long long min_kib = kMinAddressSpaceKiB);

/// For the binaries that link LibTorch, first thing in main(): prints address_space_shortfall()
/// to stderr and returns true when the limit is too low (the caller then exits 1).
bool refuse_low_address_space(const std::string& program);

}  // namespace dfnf
