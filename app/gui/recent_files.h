// The File ▸ open recent list, kept between sessions in a small text file (one
// absolute path a line, newest first). Losing it costs nothing, so reading is
// forgiving: a missing, unreadable, oversized or binary file gives an empty or
// shorter list, never an error; a path that no longer exists stays listed (the
// open then says why it fails), as desktop tools do.
#pragma once
#include <string>
#include <vector>

#include "util/error.h"

namespace pl::gui {

constexpr size_t kMaxRecentFiles = 8;

// Where the list lives: $PIPELENS_CONFIG_DIR, else $XDG_CONFIG_HOME/pipelens,
// else $HOME/.config/pipelens (the XDG base-directory rule), + "/recent-files".
// "" when none of them is set: the list then lasts for the session only.
std::string defaultRecentFilesPath();

class RecentFiles {
public:
    RecentFiles() = default;          // session only: never read or written
    explicit RecentFiles(std::string path);  // reads `path` if it is there

    const std::vector<std::string>& paths() const { return paths_; }
    // Puts `path` (made absolute) first, drops older copies and the ninth;
    // saves. A failed save is returned for the window's message line; the
    // list in memory is updated either way.
    Status add(const std::string& path);

private:
    std::string file_;
    std::vector<std::string> paths_;
};

}  // namespace pl::gui
