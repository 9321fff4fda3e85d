// The file fence (file_fence.h). POSIX calls, because the checks must be made on
// the descriptor that is read: std::filesystem checks a path, and the file at a
// path can change between the check and the open.
#include "util/file_fence.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/safe_text.h"

namespace pl {

namespace {

std::string realPath(const std::string& path) {
    char resolved[PATH_MAX];
    if (::realpath(path.c_str(), resolved) == nullptr) return "";
    return resolved;
}

// The path the kernel opened for fd: every symbolic link already followed.
std::string descriptorPath(int fd, const std::string& path) {
    char link[PATH_MAX];
    std::string proc = "/proc/self/fd/" + std::to_string(fd);
    ssize_t n = ::readlink(proc.c_str(), link, sizeof link - 1);
    if (n > 0) return std::string(link, size_t(n));
    return realPath(path);  // no /proc: resolve the path instead
}

const char* fileKind(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

}  // namespace

std::string byteSizeText(size_t bytes) {
    if (bytes >= (size_t(1) << 20) && bytes % (size_t(1) << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
    if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
    return std::to_string(bytes) + " bytes";
}

std::string resolvedFolder(const std::string& folder) { return realPath(folder.empty() ? "." : folder); }

bool isInsideFolder(const std::string& resolvedPath, const std::string& resolvedFolderPath) {
    if (resolvedFolderPath.empty() || resolvedPath.size() <= resolvedFolderPath.size()) return false;
    if (resolvedPath.compare(0, resolvedFolderPath.size(), resolvedFolderPath) != 0) return false;
    // "/a/b" holds "/a/b/c", not "/a/bc"; the root "/" holds everything.
    return resolvedFolderPath.back() == '/' || resolvedPath[resolvedFolderPath.size()] == '/';
}

FencedFile::~FencedFile() {
    if (fd_ >= 0) ::close(fd_);
}

Expected<FencedFile> openFenced(const std::string& path, const FileFence& fence) {
    const std::string shown = escapeForMessage(path);
    const std::string role = fence.role.empty() ? "file" : fence.role;
    // O_NONBLOCK: opening a FIFO with no writer would otherwise wait forever.
    int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        int error = errno;
        if (error == ENOENT) return Error{shown, role + " not found", "check the path"};
        return Error{shown, "cannot open the " + role + ": " + std::strerror(error), "check its permissions"};
    }
    FencedFile file(fd, 0);
    struct stat info {};
    if (::fstat(fd, &info) != 0)
        return Error{shown, std::string("cannot read the file's status: ") + std::strerror(errno), ""};
    if (!S_ISREG(info.st_mode))
        return Error{shown, std::string("is ") + fileKind(info.st_mode) + ", not a regular file",
                     "give the path of an ordinary file"};
    if (!fence.folder.empty()) {
        std::string folder = resolvedFolder(fence.folder);
        std::string resolved = descriptorPath(fd, path);
        if (folder.empty() || resolved.empty() || !isInsideFolder(resolved, folder))
            return Error{shown, "resolves to " + escapeForMessage(resolved.empty() ? "an unknown place" : resolved) +
                                    ", outside " + escapeForMessage(folder.empty() ? fence.folder : folder),
                         "keep the " + role + " in that folder itself, not behind a symbolic link"};
    }
    if (info.st_size < 0 || uint64_t(info.st_size) > uint64_t(fence.maxBytes))
        return Error{shown, "is " + std::to_string(info.st_size) + " bytes, more than the " +
                                byteSizeText(fence.maxBytes) + " pipelens reads for a " + role,
                     "use a smaller file"};
    file.size = uint64_t(info.st_size);
    return file;  // moved implicitly (a local returned as Expected)
}

Expected<std::string> readFenced(const std::string& path, const FileFence& fence) {
    Expected<FencedFile> file = openFenced(path, fence);
    if (!file) return file.error();
    // Read what fstat said, never more (the file may be growing).
    std::string bytes(size_t(file->size), '\0');
    size_t got = 0;
    while (got < bytes.size()) {
        ssize_t n = ::read(file->fd(), bytes.data() + got, bytes.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0)
            return Error{escapeForMessage(path), std::string("cannot read the ") +
                                                     (fence.role.empty() ? "file" : fence.role) + ": " +
                                                     std::strerror(errno), ""};
        if (n == 0) break;  // shrank meanwhile: keep what is there
        got += size_t(n);
    }
    bytes.resize(got);
    return bytes;
}

}  // namespace pl
