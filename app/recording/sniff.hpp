// Telling a recording from a raw byte stream by its first bytes.
#ifndef RONNY_RECORDING_SNIFF_HPP
#define RONNY_RECORDING_SNIFF_HPP

#include <cstddef>
#include <cstdint>
#include <string>

namespace ronny::recording {

// True when the bytes start with the recording magic "RONNYREC", or are a
// non-empty beginning of it (a recording cut short inside its magic). Pass
// at least format::kMagicSize bytes when the input has that many.
bool looksLikeRecording(const uint8_t *data, std::size_t length);

// The same for a file's first bytes; false when it cannot be read.
bool isRecordingFile(const std::string &path);

} // namespace ronny::recording

#endif
