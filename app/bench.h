// pipelens bench: the speed/accuracy study (bench_study.cpp, issue 5) and,
// with --perf, model against GL frame times (bench_perf.cpp, issue 6).
#pragma once
#include "cli_options.h"

namespace pl::cli {
// pipelens bench [SCENE|all] [--csv FILE] [--chart FILE.svg] [--budget E] [--runs N] [--sweeps] [--perf [--scaling]]
int runBench(const Options& o);
// The study: every method timed and measured against the exact reference.
int runBenchStudy(const Options& o);
// --perf: frame time of the model engine against the GL engine (bench_perf.cpp).
int runBenchPerf(const Options& o);
}  // namespace pl::cli
