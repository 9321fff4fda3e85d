// Pass 1 and 2 of the glTF loader: the file itself, the .glb container, the
// buffer and image URIs, and the folder fence given to tinygltf as its file-system
// callbacks (a second fence: tinygltf also searches the working directory).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "scene/gltf_internal.h"

namespace pl::gltf {

namespace fs = std::filesystem;

namespace {
uint32_t readU32le(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

std::string percentDecode(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

}  // namespace

Expected<std::vector<unsigned char>> readWholeFile(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec))
        return Error{path, "file not found", "check the path; it is relative to the working directory"};
    if (!fs::is_regular_file(path, ec)) return Error{path, "not a regular file", ""};
    auto size = fs::file_size(path, ec);
    if (ec) return Error{path, "cannot read the file size: " + ec.message(), ""};
    if (size > kMaxFileBytes) return Error{path, "file is larger than 512 MiB", "use a smaller model"};
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{path, "cannot open the file", "check its permissions"};
    std::vector<unsigned char> bytes(static_cast<size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
        return Error{path, "cannot read the file", ""};
    return bytes;
}

// The JSON chunk of a .glb (glTF 2.0 §4.4): a 12-byte header "glTF", version 2,
// total length; then chunk 0, which must be JSON: its length and type, then text.
Expected<std::string> glbJsonChunk(const std::string& path, const std::vector<unsigned char>& bytes) {
    const uint32_t kMagic = 0x46546C67;      // "glTF"
    const uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
    if (bytes.size() < 20 || readU32le(bytes.data()) != kMagic)
        return Error{path, "not a binary glTF (.glb) file: the header is not \"glTF\"",
                     "a text glTF file must end in .gltf"};
    if (readU32le(bytes.data() + 4) != 2)
        return Error{path + ": header.version", "is " + std::to_string(readU32le(bytes.data() + 4)) +
                                                    "; only glTF 2 is supported", ""};
    uint32_t chunkLength = readU32le(bytes.data() + 12);
    if (readU32le(bytes.data() + 16) != kJsonChunk)
        return Error{path + ": chunk 0", "the first chunk is not JSON", ""};
    if (chunkLength > bytes.size() - 20)
        return Error{path + ": chunk 0", "the JSON chunk claims " + std::to_string(chunkLength) +
                                             " bytes but the file holds only " +
                                             std::to_string(bytes.size() - 20) + " after the header",
                     "the file is truncated"};
    return std::string(reinterpret_cast<const char*>(bytes.data()) + 20, chunkLength);
}

// 1-based line of a byte offset, for "file.gltf:12".
size_t lineOfOffset(const std::string& text, size_t offset) {
    offset = std::min(offset, text.size());
    return 1 + size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(offset), '\n'));
}

// Why a URI may not be read, or "" if it may. Data URIs are embedded. Anything
// else must be a relative path that stays inside the glTF file's folder: read
// lexically, after percent-decoding (tinygltf decodes before it opens), a ".."
// may not climb above the folder, and absolute paths and URLs are refused.
std::string uriRefusal(const std::string& uri) {
    if (uri.rfind("data:", 0) == 0) return "";
    std::string path = percentDecode(uri);
    if (path.empty()) return "is empty";
    if (path.find("://") != std::string::npos || path.rfind("file:", 0) == 0)
        return "is a URL; only files beside the glTF file are read";
    if (path[0] == '/' || path[0] == '\\' || (path.size() > 1 && path[1] == ':'))
        return "is an absolute path; only files beside the glTF file are read";
    if (path.find('\0') != std::string::npos) return "contains a NUL character";
    int depth = 0;
    std::string segment;
    for (size_t i = 0; i <= path.size(); ++i) {
        if (i == path.size() || path[i] == '/' || path[i] == '\\') {
            if (segment == "..") {
                if (--depth < 0) return "leaves the glTF file's folder";
            } else if (!segment.empty() && segment != ".") {
                ++depth;
            }
            segment.clear();
        } else {
            segment += path[i];
        }
    }
    return "";
}

// ---------------------------------------------------------------------------
// Pass 2: tinygltf, fenced in to the file's folder.

bool FolderFence::contains(const std::string& candidate) const {
    std::error_code ec;
    fs::path resolved = fs::weakly_canonical(fs::absolute(candidate, ec), ec);
    if (ec) return false;
    // Inside means: the folder's components are a prefix of the candidate's.
    fs::path root(folder);
    auto [folderEnd, candidateIt] = std::mismatch(root.begin(), root.end(), resolved.begin(), resolved.end());
    return folderEnd == root.end() && candidateIt != resolved.end();
}

namespace {

bool fenceFileExists(const std::string& path, void* user) {
    auto* fence = static_cast<FolderFence*>(user);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;
    if (fence->contains(path)) return true;
    // There, but outside the folder (through a symbolic link, or tinygltf's second
    // search path, the working directory): refused, and remembered for the message.
    fence->refused.push_back(path);
    return false;
}

// No "~" or "$VAR" expansion: a file's URI means a path relative to its folder.
std::string fenceExpandFilePath(const std::string& path, void*) { return path; }

bool fenceReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                        void* user) {
    auto* fence = static_cast<FolderFence*>(user);
    if (!fence->contains(path)) {
        fence->refused.push_back(path);
        if (err) *err += "refused to read " + path + ": outside the glTF file's folder";
        return false;
    }
    Expected<std::vector<unsigned char>> bytes = readWholeFile(path);
    if (!bytes) {
        if (err) *err += bytes.error().message();
        return false;
    }
    *out = std::move(*bytes);
    return true;
}

bool fenceWriteWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "the loader writes no files";
    return false;
}

}  // namespace

tinygltf::FsCallbacks fenceCallbacks(FolderFence& fence) {
    return {&fenceFileExists, &fenceExpandFilePath, &fenceReadWholeFile, &fenceWriteWholeFile, &fence};
}

std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    std::replace(text.begin(), text.end(), '\n', ';');
    return text;
}

}  // namespace pl::gltf
