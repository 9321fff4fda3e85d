#include "bench.h"

namespace pl::cli {

int runBench(const Options& o) {
    if (o.perf) return runBenchPerf(o);
    return runBenchStudy(o);
}

}  // namespace pl::cli
