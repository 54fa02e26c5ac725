#include "cli/input.hpp"

#include <cerrno>
#include <cstring>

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
    if (!file_)
        error_ = path + ": " + std::strerror(errno);
    owned_ = file_ != nullptr;
}

Input::~Input()
{
    if (owned_)
        std::fclose(file_);
}

} // namespace ronny::cli
