// Opening a FILE argument of the `ronny` tool, where "-" means stdin.
#ifndef RONNY_CLI_INPUT_HPP
#define RONNY_CLI_INPUT_HPP

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace ronny::cli {

// A readable binary stream for a path or "-"; closes what it opened.
class Input {
public:
    explicit Input(const std::string &path);
    ~Input();
    Input(const Input &) = delete;
    Input &operator=(const Input &) = delete;

    bool ok() const { return file_ != nullptr; }
    std::FILE *file() const { return file_; }
    const std::string &error() const { return error_; } // why it could not be opened
    const std::string &name() const { return name_; }   // for messages: the path or "stdin"

    // Reads what is there, up to `capacity` bytes, without waiting for more
    // than some (a pipe or a growing file gives what it has): the bytes read,
    // 0 at the end, -1 on an error (errno says which). Do not mix with
    // reading through file().
    long readSome(uint8_t *data, std::size_t capacity);

private:
    std::FILE *file_ = nullptr;
    bool owned_ = false;
    std::string error_;
    std::string name_;
};

} // namespace ronny::cli

#endif
