// One gate for every file the program opens from a user's data (a glTF file, its
// external buffers, lesson.json, lesson.md, a lesson's scene file): the file is
// opened once, then checked on that open descriptor, so what is checked is what
// is read.
//   - regular files only: fstat on the descriptor, so a FIFO, a directory or a
//     symbolic link to /dev/zero is refused (the open itself is O_NONBLOCK, so a
//     FIFO with no writer cannot block it);
//   - inside the allowed folder after every symbolic link is resolved (the
//     descriptor's own path, /proc/self/fd, or realpath where /proc is absent),
//     so a link, or a link to a folder, cannot lead out of it;
//   - at most maxBytes, checked from fstat before a byte is read (and the read
//     stops there, should the file grow meanwhile).
// Each refusal is an Error naming the file, what it is, and what to do.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "util/error.h"

namespace pl {

struct FileFence {
    std::string folder;   // the allowed folder, as given (resolved inside); empty: anywhere
    size_t maxBytes = 0;  // the size cap, stated in the refusal
    std::string role;     // what the file is for, in messages: "lesson text", "glTF buffer"
};

// The canonical form of a folder (every link resolved), or "" if it does not exist.
std::string resolvedFolder(const std::string& folder);

// Whether `resolvedPath` (canonical) lies inside `resolvedFolderPath` (canonical).
bool isInsideFolder(const std::string& resolvedPath, const std::string& resolvedFolderPath);

// A file opened and checked through the fence, not yet read; closed on destruction.
class FencedFile {
public:
    FencedFile(int fd, uint64_t size) : fd_(fd), size(size) {}
    FencedFile(FencedFile&& other) noexcept : fd_(other.fd_), size(other.size) { other.fd_ = -1; }
    FencedFile(const FencedFile&) = delete;
    FencedFile& operator=(const FencedFile&) = delete;
    FencedFile& operator=(FencedFile&&) = delete;
    ~FencedFile();
    int fd() const { return fd_; }

private:
    int fd_;

public:
    uint64_t size;  // from fstat
};

// Open `path` and make every check of the fence; nothing is read.
Expected<FencedFile> openFenced(const std::string& path, const FileFence& fence);

// The whole file at `path`, through the fence.
Expected<std::string> readFenced(const std::string& path, const FileFence& fence);

// "512 MiB", "1 MiB", "64 KiB", for a size cap in a message.
std::string byteSizeText(size_t bytes);

}  // namespace pl
