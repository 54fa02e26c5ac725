#include "cli/output.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace ronny::cli {
namespace {

int firstError = 0;

void noteError()
{
    if (firstError == 0)
        firstError = errno != 0 ? errno : EIO;
}

} // namespace

void writeOut(const char *data, std::size_t length)
{
    if (firstError != 0 || length == 0)
        return;
    errno = 0;
    if (std::fwrite(data, 1, length, stdout) != length)
        noteError();
}

void writeOutf(const char *format, ...)
{
    char text[1024];
    va_list args;
    va_start(args, format);
    const int length = std::vsnprintf(text, sizeof text, format, args);
    va_end(args);
    if (length > 0)
        writeOut(text, std::min(static_cast<std::size_t>(length), sizeof text - 1));
}

void flushOut()
{
    if (firstError != 0)
        return;
    errno = 0;
    if (std::fflush(stdout) != 0)
        noteError();
}

bool outputFailed() { return firstError != 0; }

bool finishOutput(const char *command)
{
    flushOut();
    if (std::ferror(stdout))
        noteError();
    if (firstError == 0)
        return true;
    std::fprintf(stderr, "ronny%s%s: cannot write the output: %s\n", command ? " " : "", command ? command : "",
                 std::strerror(firstError));
    return false;
}

} // namespace ronny::cli
