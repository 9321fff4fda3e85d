// What either engine returns for one frame.
#pragma once
#include "trace/trace.h"

namespace pl {
struct RenderResult {
    Frame frame;
    Trace trace;
};
}  // namespace pl
