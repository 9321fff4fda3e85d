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
    // Settings from the defaults plus the method flags; a lesson's own settings
    // take the place of the defaults through applyMethodFlags(lesson.settings, …).
    RenderSettings settings;
    std::vector<std::pair<std::string, std::string>> methodFlags;  // as given, in order
    EngineChoice engine = EngineChoice::Model;
    bool engineGiven = false;
    std::optional<std::pair<int, int>> pixel;  // image coordinates: x from the left, y from the top
    std::string out;
    // --vertex FILE --fragment FILE: a shader pair of the user's instead of the lit shaders (issue 11).
    std::string vertexShader, fragmentShader;
    bool json = false;
    bool shaderRecord = false;  // inspect --shader-record: the lit shaders on the interpreter, recorded at the pixel
    bool help = false;
    // bench
    std::string csv;
    std::string chart;
    std::optional<double> budget;
    bool perf = false;
    bool scaling = false;  // bench --perf --scaling: frame time against triangles and pixels
    bool sweeps = false;   // bench --sweeps: only the error-against-parameter sweeps, no timed studies
    int runs = 0;  // 0: the command's default
};

// Apply method flags (--size, --interpolation, --brdf, …) to settings. Returns an
// Error naming the flag for a bad value; settings may be partly changed then.
Status applyMethodFlags(RenderSettings& settings, const std::vector<std::pair<std::string, std::string>>& flags);
bool isMethodFlag(const std::string& flag);

// argv[1] is the command (or absent); the rest are options and positionals.
Expected<Options> parseOptions(const std::vector<std::string>& args);

Expected<std::pair<int, int>> parsePair(const std::string& text, char separator, const std::string& option);

// A whole number in min..max, or an Error naming the option and the range.
// Checked before narrowing: 4294967300 is refused, not wrapped to 4.
Expected<int> parseWholeNumber(const std::string& text, const std::string& option, long long min, long long max);
// A finite number in min..max (NaN and ±Inf refused: a NaN passes through std::clamp).
Expected<double> parseFiniteNumber(const std::string& text, const std::string& option, double min, double max);

}  // namespace pl::cli
