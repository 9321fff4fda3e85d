#include "util/safe_text.h"

#include <cstdio>
#include <unordered_map>

namespace pl {

std::string escapeForMessage(const std::string& text, size_t maxChars) {
    std::string out;
    out.reserve(std::min(text.size(), maxChars) + 8);
    size_t i = 0;
    for (; i < text.size() && out.size() < maxChars; ++i) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7F) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        } else {
            out += char(c);
        }
    }
    if (i < text.size()) {
        // Do not leave half a UTF-8 sequence: drop continuation bytes (10xxxxxx)
        // and the lead byte they belong to.
        while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
        if (!out.empty() && (static_cast<unsigned char>(out.back()) & 0x80)) out.pop_back();
        out += "…";
    }
    return out;
}

std::vector<std::string> collapseRepeats(const std::vector<std::string>& lines) {
    std::vector<std::string> unique;
    std::vector<size_t> counts;
    std::unordered_map<std::string, size_t> slot;
    for (const std::string& line : lines) {
        auto [it, inserted] = slot.emplace(line, unique.size());
        if (inserted) {
            unique.push_back(line);
            counts.push_back(1);
        } else {
            ++counts[it->second];
        }
    }
    for (size_t i = 0; i < unique.size(); ++i)
        if (counts[i] > 1) unique[i] += " (×" + std::to_string(counts[i]) + ")";
    return unique;
}

}  // namespace pl
