// Placeholder for `pipelens bench --perf` (issue 6, the lead replaces this file).
#include <iostream>

#include "bench.h"

namespace pl::cli {

int runBenchPerf(const Options&) {
    std::cerr << "pipelens bench --perf: not built yet\n";
    return 3;
}

}  // namespace pl::cli
