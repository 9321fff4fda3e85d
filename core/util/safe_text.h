// Text from a file, made safe to print: a URI, a mesh name, a lesson title or a
// JSON parser's message may hold control characters (an ESC sequence clears a
// terminal), so every message that quotes file text passes it through here.
#pragma once
#include <string>
#include <vector>

namespace pl {

// Control characters (below 0x20, and 0x7F) as \xHH; everything else, UTF-8
// included, unchanged. Escaping twice changes nothing, so a message built from
// already-escaped parts can be escaped again at a module boundary.
// Longer than maxChars: cut there (at a character boundary) and "…" added.
std::string escapeForMessage(const std::string& text, size_t maxChars = 4096);

// Identical lines once each, in first-seen order, a repeated one with its count:
// "x", "x", "y" → "x (×2)", "y".
std::vector<std::string> collapseRepeats(const std::vector<std::string>& lines);

}  // namespace pl
