#include "sim/bounded_text_file.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ronny::sim {

namespace {

std::optional<std::string> readOpenFile(int fd, std::size_t limit, const std::string &what, std::string *why)
{
    struct stat status {};
    if (::fstat(fd, &status) == 0 && S_ISDIR(status.st_mode)) {
        *why = "cannot read the file: " + std::string(std::strerror(EISDIR));
        return std::nullopt;
    }
    std::string text;
    char chunk[4096];
    while (text.size() <= limit) {
        const ssize_t got = ::read(fd, chunk, sizeof chunk);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            *why = "cannot read the file: " + std::string(std::strerror(errno));
            return std::nullopt;
        }
        if (got == 0)
            return text;
        text.append(chunk, static_cast<std::size_t>(got));
    }
    *why = "the file is larger than " + std::to_string(limit) + " bytes, the limit for " + what;
    return std::nullopt;
}

} // namespace

std::optional<std::string> readBoundedTextFile(const std::string &path, std::size_t limit, const std::string &what,
                                               std::string *why)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        *why = "cannot open the file: " + std::string(std::strerror(errno));
        return std::nullopt;
    }
    auto text = readOpenFile(fd, limit, what, why);
    ::close(fd);
    return text;
}

} // namespace ronny::sim
