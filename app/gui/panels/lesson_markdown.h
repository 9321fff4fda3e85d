#pragma once
// The lesson text's Markdown marks, dropped for display (the words stay).
#include <string>

namespace pl::gui {

// "**strong**", "*emphasis*" and "`code`" lose their marks. A single '*' is an
// emphasis mark only where Markdown's flanking rule makes it one: an opener
// starts a word ("*are" after a space, a bracket or the line's start) and its
// closer ends one ("are*" before a space, punctuation or the end), so a product
// written "a * b" or "2*x" keeps its star.
std::string withoutEmphasisMarks(std::string text);

}  // namespace pl::gui
