#include "recording/sniff.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>

#include "recording/format.hpp"

namespace ronny::recording {

bool looksLikeRecording(const uint8_t *data, std::size_t length)
{
    const std::size_t compared = std::min(length, format::kMagicSize);
    return compared > 0 && std::memcmp(data, format::kMagic, compared) == 0;
}

bool isRecordingFile(const std::string &path)
{
    std::ifstream file(path, std::ios::binary);
    char start[format::kMagicSize];
    file.read(start, sizeof start);
    return looksLikeRecording(reinterpret_cast<const uint8_t *>(start),
                              static_cast<std::size_t>(file.gcount()));
}

} // namespace ronny::recording
