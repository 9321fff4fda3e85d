#include "fuzz_input.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace pl::fuzz {

namespace {
struct Scratch {
    std::string path;
    ~Scratch() {
        std::error_code ec;
        if (!path.empty()) std::filesystem::remove_all(path, ec);
    }
};
}  // namespace

const std::string& scratchDir(const char* target) {
    static Scratch scratch;
    if (scratch.path.empty()) {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/pipelens-fuzz-" + target + "-XXXXXX";
        std::vector<char> name(pattern.begin(), pattern.end());
        name.push_back('\0');
        if (!mkdtemp(name.data())) {
            std::perror("pipelens fuzz: mkdtemp");
            std::abort();
        }
        scratch.path = name.data();
    }
    return scratch.path;
}

void writeInput(const std::string& path, const uint8_t* data, size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    bool ok = f != nullptr;
    if (ok && size > 0) ok = std::fwrite(data, 1, size, f) == size;
    if (f) ok = std::fclose(f) == 0 && ok;
    if (!ok) {
        std::perror(("pipelens fuzz: writing " + path).c_str());
        std::abort();
    }
}

}  // namespace pl::fuzz
