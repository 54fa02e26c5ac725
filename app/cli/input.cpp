#include "cli/input.hpp"

#include <cerrno>
#include <cstring>

#include <sys/stat.h>
#include <unistd.h>

namespace ronny::cli {

Input::Input(const std::string &path)
{
    if (path == "-") {
        file_ = stdin;
        name_ = "stdin";
        return;
    }
    name_ = path;
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) {
        error_ = path + ": " + std::strerror(errno);
        return;
    }
    owned_ = true;
    // A directory opens, but every read fails (or, on some systems, reads
    // nothing): refuse it here with the reason.
    struct stat status {};
    if (::fstat(::fileno(file_), &status) == 0 && S_ISDIR(status.st_mode)) {
        error_ = path + ": " + std::strerror(EISDIR);
        std::fclose(file_);
        file_ = nullptr;
        owned_ = false;
    }
}

long Input::readSome(uint8_t *data, std::size_t capacity)
{
    for (;;) {
        const ssize_t got = ::read(::fileno(file_), data, capacity);
        if (got >= 0 || errno != EINTR)
            return static_cast<long>(got);
    }
}

Input::~Input()
{
    if (owned_)
        std::fclose(file_);
}

} // namespace ronny::cli
