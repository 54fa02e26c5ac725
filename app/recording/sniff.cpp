#include "recording/sniff.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>

#include "recording/format.hpp"
#include "recording/session_header.hpp"

namespace ronny::recording {

bool looksLikeRecording(const uint8_t *data, std::size_t length)
{
    // A flipped bit in the magic still names a recording: reading it as raw
    // bytes would say nothing of the damage.
    return startsWithMagic(data, length);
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
