// Pass 1 and 2 of the glTF loader: the file itself, the .glb container, the
// buffer and image URIs, and the folder fence given to tinygltf as its file-system
// callbacks (a second fence: tinygltf also searches the working directory).
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "scene/gltf_internal.h"
#include "util/file_fence.h"
#include "util/safe_text.h"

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

Expected<std::string> readGltfFile(const std::string& path, const std::string& allowedFolder) {
    return readFenced(path, FileFence{allowedFolder, kMaxFileBytes, "glTF file"});
}

// A .glb (glTF 2.0 §4.4): a 12-byte header (magic "glTF", version 2, length of
// the whole file), then chunks of [length, type, data]: chunk 0 is JSON, an
// optional chunk 1 is BIN, later chunks are ignored. Every length is checked here
// against the file's real size, so tinygltf only ever sees a consistent file
// (tinygltf 2.7 checks the BIN chunk's length without its 8-byte header, and
// reads past the end of a file whose BIN chunk claims the last 8 bytes).
Expected<GlbChunks> glbChunks(const std::string& path, const std::string& file) {
    const uint32_t kMagic = 0x46546C67;      // "glTF"
    const uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
    const uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
    const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
    const uint64_t size = file.size();
    if (size < 12 || readU32le(bytes) != kMagic)
        return Error{path, "not a binary glTF (.glb) file: the header is not \"glTF\"",
                     "a text glTF file must end in .gltf"};
    if (readU32le(bytes + 4) != 2)
        return Error{path + ": header.version", "is " + std::to_string(readU32le(bytes + 4)) +
                                                    "; only glTF 2 is supported", ""};
    const uint64_t length = readU32le(bytes + 8);
    if (length != size)
        return Error{path + ": header.length", "says the file is " + std::to_string(length) + " bytes, but it is " +
                                                   std::to_string(size),
                     length > size ? "the file is truncated" : "the file has bytes after its last chunk"};
    if (size < 20)
        return Error{path + ": chunk 0", "the file ends inside the JSON chunk's header (" + std::to_string(size) +
                                             " bytes; a .glb needs at least 20)",
                     "the file is truncated"};
    GlbChunks chunks;
    const uint64_t jsonLength = readU32le(bytes + 12);
    if (readU32le(bytes + 16) != kJsonChunk)
        return Error{path + ": chunk 0", "the first chunk is not JSON", ""};
    if (jsonLength > size - 20)
        return Error{path + ": chunk 0 (JSON)", "claims " + std::to_string(jsonLength) + " bytes, but only " +
                                                    std::to_string(size - 20) + " follow its header",
                     "the file is truncated"};
    chunks.json.assign(file, 20, size_t(jsonLength));
    uint64_t next = 20 + jsonLength;
    if (next == size) return chunks;  // no BIN chunk
    if (size - next < 8)
        return Error{path + ": chunk 1", "the file ends " + std::to_string(size - next) +
                                             " bytes after the JSON chunk, inside the next chunk's 8-byte header",
                     "the file is truncated"};
    const uint64_t binLength = readU32le(bytes + next);
    if (readU32le(bytes + next + 4) != kBinChunk) return chunks;  // not BIN: an extension's chunk, ignored
    if (binLength > size - next - 8)
        return Error{path + ": chunk 1 (BIN)", "claims " + std::to_string(binLength) + " bytes, but only " +
                                                   std::to_string(size - next - 8) + " follow its header",
                     "the file is truncated"};
    if (binLength == 0 || binLength % 4 != 0)
        return Error{path + ": chunk 1 (BIN)", "is " + std::to_string(binLength) +
                                                   " bytes; glTF requires a positive multiple of 4",
                     "re-export the file"};
    chunks.binLength = size_t(binLength);
    return chunks;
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

// Each external buffer (buffers[i].uri, not a data URI) before tinygltf looks for
// it: there, through the fence, and as long as byteLength says. tinygltf's own
// messages name neither the buffer nor the path it tried.
Status checkExternalBuffers(const std::string& path, const json& root, const std::string& folder) {
    auto buffers = root.find("buffers");
    if (buffers == root.end()) return Status::success();
    for (size_t i = 0; i < buffers->size(); ++i) {
        const json& buffer = (*buffers)[i];
        auto uri = buffer.find("uri");
        if (uri == buffer.end() || uri->get<std::string>().rfind("data:", 0) == 0) continue;
        const std::string field = path + ": " + indexed("buffers", i) + ".uri";
        const std::string tried = (fs::path(folder) / percentDecode(uri->get<std::string>())).string();
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(tried, ec)))
            return Error{field, "\"" + uri->get<std::string>() + "\" was not found (tried " + tried + ")",
                         "put the buffer file beside the glTF file, or fix the uri"};
        Expected<FencedFile> opened = openFenced(tried, FileFence{folder, kMaxExternalBytes, "glTF buffer"});
        if (!opened) return Error{field, opened.error().message(), ""};
        const uint64_t byteLength = buffer.at("byteLength").get<uint64_t>();
        if (opened->size < byteLength)
            return Error{path + ": " + indexed("buffers", i) + ".byteLength",
                         "is " + std::to_string(byteLength) + ", but " + tried + " holds only " +
                             std::to_string(opened->size) + " bytes",
                         "the buffer file is truncated, or byteLength is wrong"};
    }
    return Status::success();
}

// ---------------------------------------------------------------------------
// Pass 2: tinygltf, fenced in to the file's folder.

bool FolderFence::contains(const std::string& candidate) const {
    std::string resolved = resolvedFolder(candidate);  // realpath, links resolved
    return !resolved.empty() && isInsideFolder(resolved, folder);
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
    // Every buffer and image together at most kMaxExternalBytes: a small file
    // could otherwise name one large file a thousand times.
    size_t left = kMaxExternalBytes - std::min(fence->bytesRead, kMaxExternalBytes);
    Expected<std::string> bytes =
        readFenced(path, FileFence{fence->folder, left, "glTF buffer or image (of the " +
                                                          byteSizeText(kMaxExternalBytes) + " all of them may take)"});
    if (!bytes) {
        if (err) *err += bytes.error().message();
        return false;
    }
    fence->bytesRead += bytes->size();
    out->assign(bytes->begin(), bytes->end());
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
