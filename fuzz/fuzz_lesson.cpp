// Fuzz target: the lesson loader (core/lesson) on one lesson folder. The input
// is lesson.json, optionally followed by a line "--- lesson.md ---" and the
// lesson text (the seeds are built that way from lessons/ and
// tests/data/lessons/bad); without that line the text is a one-line lesson.md.
// Any input must give a Lesson or an Error — never a crash, a hang or a
// sanitizer report.
#include <string>

#include "fuzz_input.h"
#include "lesson/lesson.h"

namespace {
constexpr const char kTextSeparator[] = "\n--- lesson.md ---\n";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string folder = pl::fuzz::scratchDir("lesson");
    const std::string input(reinterpret_cast<const char*>(data), size);
    const size_t cut = input.find(kTextSeparator);
    const std::string json = input.substr(0, cut);
    const std::string text = cut == std::string::npos ? std::string("# A lesson\n")
                                                      : input.substr(cut + sizeof(kTextSeparator) - 1);
    pl::fuzz::writeInput(folder + "/lesson.json", reinterpret_cast<const uint8_t*>(json.data()), json.size());
    pl::fuzz::writeInput(folder + "/lesson.md", reinterpret_cast<const uint8_t*>(text.data()), text.size());
    auto lesson = pl::loadLesson(folder, folder);
    if (!lesson) (void)lesson.error().message().size();
    return 0;
}
