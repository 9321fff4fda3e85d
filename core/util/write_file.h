// Writing a whole file, checked: every write the program makes (PNG, JSON, CSV,
// SVG) goes through here, so a full disk or a read-only folder is an Error naming
// the file — never a "wrote" for a file that is not there.
#pragma once
#include <string>
#include <string_view>

#include "util/error.h"

namespace pl {

// Writes `bytes` to `path`, replacing it. Fails (with strerror's reason) if the
// file cannot be opened, any byte cannot be written, or closing it fails — a
// buffered write to a full disk is only reported by the flush in fclose
// (/dev/full: "No space left on device").
Status writeWholeFile(const std::string& path, std::string_view bytes);

}  // namespace pl
