// The process's peak resident memory, for the outputs and benchmarks that report it.
#pragma once

namespace kneewear {

/// The peak resident set size of this process so far (MB), from getrusage.
double getPeakMemoryMegabytes();

}  // namespace kneewear
