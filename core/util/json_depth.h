// JSON nesting depth, measured before a parser sees the text. nlohmann's parser
// (and tinygltf's, which is nlohmann) recurse once per level of [ or {, and so do
// the copy and destructor of the value they build: 20,000 levels overflow the
// stack. A scan that counts depth outside strings costs one pass and no memory.
#pragma once
#include <cstddef>
#include <string>

#include "util/error.h"

namespace pl {

// Far beyond any real glTF or lesson (a glTF's deepest standard path, an
// extension's extras, is under 10), far below what a thread's stack takes.
constexpr size_t kMaxJsonDepth = 128;

struct JsonDepth {
    size_t depth = 0;   // the deepest nesting reached (capped at limit + 1)
    size_t offset = 0;  // byte offset where it first went past the limit
};

// The deepest nesting of [ and { in `text`, not counting brackets inside strings
// (a backslash escapes the next character there). Stops once past `limit`.
JsonDepth jsonNestingDepth(const std::string& text, size_t limit = kMaxJsonDepth);

// An Error naming `file` and the line where the nesting goes past the limit, or
// success. For text that is not JSON at all the parser reports the syntax later.
Status checkJsonDepth(const std::string& text, const std::string& file, size_t limit = kMaxJsonDepth);

}  // namespace pl
