// pipelens shader-test FILE… [--engine model|gl|both] [--csv OUT] [--files-from LIST]
// pipelens shader-test --list-selected ROOT [--every N]
//
// Runs each file on the chosen engines and prints one line per file with each
// engine's verdict, then a summary line (counts per verdict per engine, and
// how often the two agree). --list-selected walks piglit's spec/glsl-1.10 …
// glsl-4.50 under ROOT/tests and ROOT/generated_tests and prints the files this
// runner covers (vertex + fragment stages and the commands shader_test.h lists),
// sorted, with a count per version folder on stderr.
#include "cli_shader_test.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "gl/gl_shader_test.h"
#include "shader_test/model_seam_link.h"
#include "shader_test/model_shader_test.h"
#include "shader_test/shader_test_run.h"
#include "util/file_fence.h"
#include "util/safe_text.h"
#include "util/write_file.h"

namespace pl::cli {

using namespace pl::shadertest;
namespace fs = std::filesystem;

namespace {

int usage(const std::string& why) {
    std::cerr << "pipelens shader-test: " << why
              << "\nusage: pipelens shader-test FILE… [--engine model|gl|both] [--csv OUT] [--files-from LIST]\n"
                 "       pipelens shader-test --list-selected ROOT [--every N]\n";
    return 2;
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) {
        if (c == '"') out += '"';
        out += (c == '\n' || c == '\r') ? ' ' : c;
    }
    return out + "\"";
}

// piglit's GLSL version folders, spec/glsl-1.10 … glsl-4.50: names of the form
// glsl-N.NN (so glsl-es-* and the suffixed glsl-1.40-compat are not among them).
bool isVersionFolder(const std::string& name) {
    static const std::regex form("glsl-[1-4]\\.[0-9]{2}");
    return std::regex_match(name, form);
}

struct Selection {
    std::vector<std::string> files;
    std::map<std::string, std::pair<int, int>> perFolder;  // folder → (selected, all)
};

Selection selectTests(const std::string& root) {
    Selection sel;
    std::vector<std::pair<std::string, std::string>> all;  // (path, version folder)
    for (const char* tree : {"tests/spec", "generated_tests/spec"}) {
        fs::path spec = fs::path(root) / tree;
        std::error_code ec;
        if (!fs::is_directory(spec, ec)) continue;
        for (const fs::directory_entry& folder : fs::directory_iterator(spec, ec)) {
            std::string name = folder.path().filename().string();
            if (!folder.is_directory() || !isVersionFolder(name)) continue;
            for (auto it = fs::recursive_directory_iterator(folder.path(), ec); it != fs::recursive_directory_iterator();
                 it.increment(ec)) {
                if (ec) break;
                if (it->is_regular_file() && it->path().extension() == ".shader_test")
                    all.emplace_back(it->path().string(), name);
            }
        }
    }
    std::sort(all.begin(), all.end());
    for (auto& [path, folder] : all) {
        auto& counts = sel.perFolder[folder];
        ++counts.second;
        auto test = loadShaderTest(path);
        if (test && test->unsupported.empty()) {
            ++counts.first;
            sel.files.push_back(path);
        }
    }
    return sel;
}

// The GL side of one test in a child process, as piglit runs each test in its
// own process: llvmpipe's compiler is the driver's, and a shader can make it
// take unbounded memory or time (piglit's glsl-fs-inline-explosion.shader_test
// grew this program to 23 GB before the kernel killed it). The child gets
// address-space and CPU-time limits; if it dies, the verdict is error, saying how.
constexpr rlim_t kGlChildBytes = rlim_t(4) << 30;  // 4 GiB of address space
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;  // GCC's -fsanitize=address
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;  // clang's
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif
constexpr rlim_t kGlChildSeconds = 120;            // CPU seconds
RunResult runGlIsolated(const ShaderTest& test, GlShaderTestEngine& gl) {
    int fds[2];
    if (pipe(fds) != 0) return {Verdict::Error, "pipe() failed: cannot run the GL side in a child process"};
    std::cout.flush();
    pid_t child = fork();
    if (child < 0) {
        close(fds[0]);
        close(fds[1]);
        return {Verdict::Error, "fork() failed: cannot run the GL side in a child process"};
    }
    if (child == 0) {
        close(fds[0]);
        rlimit memory{kGlChildBytes, kGlChildBytes}, cpu{kGlChildSeconds, kGlChildSeconds};
        // AddressSanitizer has reserved terabytes of shadow address space before
        // the fork; an address-space cap would fail its next mmap. Its builds
        // keep the CPU limit only (the tests are the ordinary build's to bound).
        if (!kAddressSanitizer) setrlimit(RLIMIT_AS, &memory);
        setrlimit(RLIMIT_CPU, &cpu);
        RunResult r = runShaderTest(test, gl);
        std::string message = std::string(1, char('0' + int(r.verdict))) + r.reason;
        size_t done = 0;
        while (done < message.size()) {
            ssize_t n = write(fds[1], message.data() + done, message.size() - done);
            if (n <= 0) break;
            done += size_t(n);
        }
        _exit(0);
    }
    close(fds[1]);
    std::string message;
    char buffer[4096];
    for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) message.append(buffer, size_t(n));
    close(fds[0]);
    int status = 0;
    waitpid(child, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !message.empty() && message[0] >= '0' && message[0] <= '3')
        return {Verdict(message[0] - '0'), message.substr(1)};
    std::string how = WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")"
                                          : "exit " + std::to_string(WEXITSTATUS(status));
    return {Verdict::Error, "the GL side (llvmpipe) died with " + how + " under its limits of " +
                                std::to_string(kGlChildBytes >> 30) + " GiB and " + std::to_string(kGlChildSeconds) +
                                " CPU seconds"};
}

struct Tally {
    std::map<Verdict, int> model, gl;
    int agree = 0, both = 0;
};

}  // namespace

int runShaderTestCommand(const std::vector<std::string>& args) {
    std::vector<std::string> files;
    std::string engine = "both", csvPath, listRoot, filesFrom;
    long every = 1;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](std::string& out) {
            if (i + 1 >= args.size()) return false;
            out = args[++i];
            return true;
        };
        if (a == "--help" || a == "-h") {
            std::cout << "pipelens shader-test FILE… [--engine model|gl|both] [--csv OUT] [--files-from LIST]\n"
                         "Runs piglit .shader_test files (the vertex + fragment subset of shader_runner's\n"
                         "format) on the model engine and on GL (llvmpipe), one line per file with each\n"
                         "engine's verdict (pass, fail, skip, error) and the first reason, then a summary.\n"
                         "--csv OUT writes one row per file: file,model,gl,reason. --files-from LIST reads\n"
                         "file names, one a line. Exit 1 if any verdict is error.\n"
                         "pipelens shader-test --list-selected ROOT [--every N]\n"
                         "Prints the files under ROOT/{tests,generated_tests}/spec/glsl-1.10…4.50 this runner\n"
                         "covers, sorted (every Nth of them with --every N), and a count per folder on stderr.\n";
            return 0;
        } else if (a == "--engine") {
            if (!value(engine) || (engine != "model" && engine != "gl" && engine != "both"))
                return usage("--engine takes model, gl or both");
        } else if (a == "--csv") {
            if (!value(csvPath)) return usage("--csv needs a file");
        } else if (a == "--list-selected") {
            if (!value(listRoot)) return usage("--list-selected needs piglit's folder (the one holding tests/ and generated_tests/)");
        } else if (a == "--files-from") {
            if (!value(filesFrom)) return usage("--files-from needs a file");
        } else if (a == "--every") {
            std::string n;
            if (!value(n)) return usage("--every needs a number");
            char* end = nullptr;
            every = std::strtol(n.c_str(), &end, 10);
            if (*end != '\0' || every < 1 || every > 1000000) return usage("--every takes a whole number 1..1000000");
        } else if (!a.empty() && a[0] == '-') {
            return usage("unknown option '" + escapeForMessage(a, 80) + "'");
        } else {
            files.push_back(a);
        }
    }

    if (!listRoot.empty()) {
        if (!fs::is_directory(listRoot)) {
            std::cerr << "pipelens shader-test: " << listRoot << ": not a folder (piglit's, holding tests/spec)\n";
            return 1;
        }
        Selection sel = selectTests(listRoot);
        for (size_t i = 0; i < sel.files.size(); i += size_t(every)) std::cout << sel.files[i] << "\n";
        int selected = 0, total = 0;
        for (auto& [folder, counts] : sel.perFolder) {
            std::cerr << folder << ": " << counts.first << " of " << counts.second << "\n";
            selected += counts.first;
            total += counts.second;
        }
        std::cerr << "selected " << selected << " of " << total << " .shader_test files\n";
        return 0;
    }
    if (!filesFrom.empty()) {
        auto list = readFenced(filesFrom, FileFence{"", 64u << 20, "file list"});
        if (!list) {
            std::cerr << "pipelens shader-test: " << list.error().message() << "\n";
            return 1;
        }
        std::istringstream in(*list);
        for (std::string line; std::getline(in, line);)
            if (!line.empty()) files.push_back(line);
    }
    if (files.empty()) return usage("no files given");

    std::unique_ptr<GlShaderTestEngine> gl;
    std::unique_ptr<ModelShaderTestEngine> model;
    if (engine != "model") gl = std::make_unique<GlShaderTestEngine>();
    if (engine != "gl") model = std::make_unique<ModelShaderTestEngine>(linkedModelSeam(), modelCapabilities());

    std::string csv = "file,model,gl,reason\n";
    Tally tally;
    bool anyError = false;
    auto start = std::chrono::steady_clock::now();
    for (const std::string& file : files) {
        RunResult m{Verdict::Skip, "not run (--engine gl)"}, g{Verdict::Skip, "not run (--engine model)"};
        auto test = loadShaderTest(file);
        if (!test) {
            m = g = RunResult{Verdict::Error, test.error().message()};
        } else {
            if (model) m = runShaderTest(*test, *model);
            if (gl) g = runGlIsolated(*test, *gl);
        }
        if (model) ++tally.model[m.verdict];
        if (gl) ++tally.gl[g.verdict];
        if (model && gl) {
            ++tally.both;
            if (m.verdict == g.verdict) ++tally.agree;
        }
        anyError = anyError || (model && m.verdict == Verdict::Error) || (gl && g.verdict == Verdict::Error);
        std::string reason;
        if (gl && !g.reason.empty()) reason = "gl: " + g.reason;
        if (model && !m.reason.empty() && !(gl && m.reason == g.reason))
            reason += std::string(reason.empty() ? "" : "; ") + "model: " + m.reason;
        else if (model && gl && m.reason == g.reason && !m.reason.empty())
            reason = g.reason;
        reason = escapeForMessage(reason, 400);
        std::cout << escapeForMessage(file, 400) << "  model=" << (model ? verdictName(m.verdict) : "-")
                  << "  gl=" << (gl ? verdictName(g.verdict) : "-") << (reason.empty() ? "" : "  " + reason) << "\n";
        csv += csvField(file) + "," + (model ? verdictName(m.verdict) : "") + "," + (gl ? verdictName(g.verdict) : "") +
               "," + csvField(reason) + "\n";
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto counts = [](const std::map<Verdict, int>& v) {
        std::string text;
        for (Verdict k : {Verdict::Pass, Verdict::Fail, Verdict::Skip, Verdict::Error}) {
            auto it = v.find(k);
            text += std::string(text.empty() ? "" : " ") + verdictName(k) + " " + std::to_string(it == v.end() ? 0 : it->second);
        }
        return text;
    };
    std::ostringstream summary;
    summary << "summary: " << files.size() << " files in " << std::fixed;
    summary.precision(1);
    summary << seconds << " s";
    if (model) summary << "; model: " << counts(tally.model);
    if (gl) summary << "; gl: " << counts(tally.gl);
    if (model && gl)
        summary << "; agree " << tally.agree << " of " << tally.both << " ("
                << (tally.both ? 100.0 * tally.agree / tally.both : 0.0) << "%)";
    std::cout << summary.str() << "\n";
    if (!csvPath.empty()) {
        if (Status s = writeWholeFile(csvPath, csv); !s) {
            std::cerr << "pipelens shader-test: " << s.error->message() << "\n";
            return 1;
        }
    }
    return anyError ? 1 : 0;
}

}  // namespace pl::cli
