// Replays files through a fuzz target's entry point without libFuzzer, so the
// normal (GCC) build and the sanitizer build test every saved regression input:
//   fuzz_replay_<target> [--skip LIST] FILE_OR_FOLDER...
// Each input must return from the loader (a clean error or a load); a crash fails
// the test by itself. LIST names inputs (one file name a line, '#' comments) that
// are known to crash on this branch and are skipped, each said on stdout.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "fuzz_input.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    std::set<std::string> skip;
    std::vector<fs::path> inputs;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--skip" && i + 1 < argc) {
            std::ifstream list(argv[++i]);
            if (!list) {
                std::cerr << "fuzz replay: cannot read the skip list " << argv[i] << "\n";
                return 2;
            }
            for (std::string line; std::getline(list, line);) {
                line = line.substr(0, line.find('#'));
                line.erase(std::remove_if(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t'; }),
                           line.end());
                if (!line.empty()) skip.insert(line);
            }
            continue;
        }
        std::error_code ec;
        if (fs::is_directory(a, ec)) {
            std::vector<fs::path> files;
            for (const auto& e : fs::directory_iterator(a, ec))
                if (e.is_regular_file()) files.push_back(e.path());
            std::sort(files.begin(), files.end());
            inputs.insert(inputs.end(), files.begin(), files.end());
        } else if (fs::is_regular_file(a, ec)) {
            inputs.emplace_back(a);
        } else {
            std::cerr << "fuzz replay: " << a << " is neither a file nor a folder\n";
            return 2;
        }
    }
    if (inputs.empty()) {
        std::cerr << "fuzz replay: no inputs given\n";
        return 2;
    }
    int replayed = 0, skipped = 0;
    for (const fs::path& p : inputs) {
        if (skip.count(p.filename().string())) {
            std::cout << "skipped (known to crash until the loader fix lands): " << p.filename().string() << "\n";
            ++skipped;
            continue;
        }
        std::ifstream in(p, std::ios::binary);
        std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::cout << "replaying " << p.filename().string() << " (" << bytes.size() << " bytes)" << std::endl;
        LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
        ++replayed;
    }
    std::cout << "replayed " << replayed << " input(s), skipped " << skipped << "\n";
    return 0;
}
