#include "util/write_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace pl {

Status writeWholeFile(const std::string& path, std::string_view bytes) {
    auto failed = [&](const char* step) {
        return Error{path, std::string("could not ") + step + " the file: " + std::strerror(errno),
                     "check that the folder exists, is writable and the disk has room"};
    };
    errno = 0;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return failed("create");
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const int writeErrno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!written) {
        errno = writeErrno;
        return failed("write");
    }
    if (!closed) return failed("finish writing");
    return Status::success();
}

}  // namespace pl
