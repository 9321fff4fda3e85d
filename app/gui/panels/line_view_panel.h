// The "Line by line" tab (issue 14, item 2): draws a LineView (gui/line_view.h)
// and changes only the view's state (fragment, stage, step, loop iterations).
#pragma once
#include "gui/line_view.h"
#include "gui/panels/panels.h"

namespace pl::gui {

struct LineViewPanelInputs {
    const LineView* view = nullptr;
    const LineRecord* record = nullptr;  // null: not recorded yet
    bool havePick = false;
    bool busy = false;                   // a newer record is being made
    PanelStyle style;
};
void drawLineViewPanel(const LineViewPanelInputs& in, LineViewState& state);

}  // namespace pl::gui
