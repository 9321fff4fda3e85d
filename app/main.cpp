// pipelens — the OpenGL pipeline, run in the open. Entry point: dispatches to
// the command-line commands (and, with a display, the front end).
#include <malloc.h>

#include <iostream>
#include <string>
#include <vector>

#include "bench.h"
#include "gl/gl_context.h"
#include "cli_commands.h"
#include "cli_scenes.h"  // runCheck
#include "cli_shader_test.h"
#include "gui/gui_run.h"

int main(int argc, char** argv) {
    using namespace pl::cli;
    // Every re-render allocates frame-sized buffers (and the GL engine its
    // read-backs). Keep freed ones in the heap instead of returning them to the
    // kernel, or each render pays tens of thousands of fresh-page faults —
    // measured: it made the model's frame time depend on what ran before it.
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && (args[0] == "--version" || args[0] == "version")) {
        std::cout << "pipelens " << PIPELENS_VERSION << "\n";
        // The renderer the GL engine draws with headless (OSMesa: llvmpipe).
        auto context = pl::GlContext::createHeadless();
        if (!context) {
            std::cout << "GL: none (" << context.error().message() << ")\n";
            return 0;
        }
        std::cout << "GL: " << (*context)->renderer() << ", " << (*context)->version() << "\n";
        return 0;
    }
    // shader-test parses its own options (piglit files, engines, --csv, --list-selected).
    if (!args.empty() && args[0] == "shader-test")
        return runShaderTestCommand(std::vector<std::string>(args.begin() + 1, args.end()));
    // The front end parses its own options (--pick, --stage, --screenshot, …).
    if (!args.empty() && args[0] == "gui") return pl::gui::runGui(std::vector<std::string>(args.begin() + 1, args.end()));
    auto options = parseOptions(args);
    if (!options) {
        std::cerr << "pipelens: " << options.error().message() << "\n";
        return 2;
    }
    const Options& o = *options;
    if (o.help) return printHelp(o.command);
    // No command: the window when there is a display; else the headless tour,
    // whose first line says there is no display.
    if (o.command.empty() && pl::gui::displayAvailable()) return pl::gui::runGui(args);
    if (o.command.empty() || o.command == "tour") return runTour(o);
    if (o.command == "list") return runList(o);
    if (o.command == "check") return runCheck(o);
    if (o.command == "render") return runRender(o);
    if (o.command == "inspect") return runInspect(o);
    if (o.command == "compare") return runCompare(o);
    if (o.command == "bench") return runBench(o);
    if (o.command == "help" && !o.positional.empty() && o.positional[0] == "gui") return pl::gui::runGui({"--help"});
    if (o.command == "help") return printHelp(o.positional.empty() ? "" : o.positional[0]);
    std::cerr << "pipelens: unknown command '" << o.command << "' (see pipelens --help)\n";
    return 2;
}
