#include "gui/panels/lesson_markdown.h"

#include <cctype>
#include <cstring>

namespace pl::gui {

namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
// What may stand before an opening mark, besides a space: "(*emphasis*)", "“*this*”".
bool opensAfter(char c) { return isSpace(c) || std::strchr("([{\"'", c) != nullptr || (c & 0x80) != 0; }
// What may follow a closing mark, besides a space.
bool closesBefore(char c) { return isSpace(c) || std::strchr(".,;:!?)]}\"'-", c) != nullptr || (c & 0x80) != 0; }

}  // namespace

std::string withoutEmphasisMarks(std::string s) {
    for (const char* mark : {"**", "`"})
        for (size_t at; (at = s.find(mark)) != std::string::npos;) s.erase(at, std::strlen(mark));
    for (size_t open = 0; (open = s.find('*', open)) != std::string::npos;) {
        const bool opener = (open == 0 || opensAfter(s[open - 1])) && open + 1 < s.size() && !isSpace(s[open + 1]) &&
                            s[open + 1] != '*';
        size_t close = std::string::npos;
        if (opener)
            for (size_t c = s.find('*', open + 2); c != std::string::npos; c = s.find('*', c + 1))
                if (!isSpace(s[c - 1]) && (c + 1 == s.size() || closesBefore(s[c + 1]))) {
                    close = c;
                    break;
                }
        if (close == std::string::npos) {
            ++open;
            continue;
        }
        s.erase(close, 1);
        s.erase(open, 1);
    }
    return s;
}

}  // namespace pl::gui
