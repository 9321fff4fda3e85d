// The headless commands: list, render, inspect, compare, tour.
#pragma once
#include "cli_options.h"

namespace pl::cli {
int runList(const Options& o);
int runRender(const Options& o);
int runInspect(const Options& o);
int runCompare(const Options& o);
// The main job with no display: render the default scene in both engines,
// inspect one fragment, and say where the files went.
int runTour(const Options& o);
int printHelp(const std::string& command);
}  // namespace pl::cli
