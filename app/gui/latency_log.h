// Where an input's time goes on its way to the screen (issue 13): timestamps of
// the steps between an event and the presented frame, written only when the
// environment variable PIPELENS_LATENCY_LOG names a file ("-": stderr). The
// times are CLOCK_MONOTONIC milliseconds, the clock bench/window_latency.cpp
// prints its own input and screen-change times in, so the two logs line up.
// Safe to call from any thread; a no-op (one load) when the log is off.
#pragma once

namespace pl::gui {

bool latencyLogOn();
// One line: "<ms> <thread> <what>" (printf-style `what`).
void latencyMark(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace pl::gui
