#include "util/json_depth.h"

#include <algorithm>

namespace pl {

JsonDepth jsonNestingDepth(const std::string& text, size_t limit) {
    JsonDepth result;
    size_t depth = 0;
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (inString) {
            if (c == '\\') ++i;  // the escaped character, whatever it is
            else if (c == '"') inString = false;
            continue;
        }
        if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            ++depth;
            if (depth > result.depth) result.depth = depth;
            if (depth > limit) {
                result.offset = i;
                return result;
            }
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return result;
}

Status checkJsonDepth(const std::string& text, const std::string& file, size_t limit) {
    JsonDepth d = jsonNestingDepth(text, limit);
    if (d.depth <= limit) return Status::success();
    size_t line = 1 + size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(d.offset), '\n'));
    return Error{file + ":" + std::to_string(line),
                 "JSON nested more than " + std::to_string(limit) + " levels deep (arrays and objects inside each other)",
                 "pipelens reads files nested at most " + std::to_string(limit) + " levels; flatten the data"};
}

}  // namespace pl
