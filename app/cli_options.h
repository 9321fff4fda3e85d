// Parsing the command line into what a command needs. Every bad value is an
// error naming the option and the accepted values.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "render_settings.h"
#include "util/error.h"

namespace pl::cli {

enum class EngineChoice { Model, Gl, Both };

struct Options {
    std::string command;
    std::vector<std::string> positional;  // e.g. the scene
    RenderSettings settings;
    EngineChoice engine = EngineChoice::Model;
    bool engineGiven = false;
    std::optional<std::pair<int, int>> pixel;  // image coordinates: x from the left, y from the top
    std::string out;
    bool json = false;
    bool help = false;
};

// argv[1] is the command (or absent); the rest are options and positionals.
Expected<Options> parseOptions(const std::vector<std::string>& args);

Expected<std::pair<int, int>> parsePair(const std::string& text, char separator, const std::string& option);

}  // namespace pl::cli
