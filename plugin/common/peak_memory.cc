#include "common/peak_memory.h"

#include <sys/resource.h>

namespace kneewear {

double getPeakMemoryMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;  // Linux reports kB
}

}  // namespace kneewear
