#include "bench.h"

#include <iostream>

namespace pl::cli {

int runBench(const Options& o) {
    if (o.scaling && !o.perf) {
        std::cerr << "pipelens bench: --scaling is a mode of --perf (use bench --perf --scaling [--chart FILE.svg])\n";
        return 2;
    }
    if (o.perf) return runBenchPerf(o);
    return runBenchStudy(o);
}

}  // namespace pl::cli
