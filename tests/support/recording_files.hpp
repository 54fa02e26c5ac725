// Helpers of the recording tests (and of the CLI tests of the recording
// commands): scratch files and recordings written from chunks.
#ifndef RONNY_TESTS_SUPPORT_RECORDING_FILES_HPP
#define RONNY_TESTS_SUPPORT_RECORDING_FILES_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "recording/session_header.hpp"
#include "tests/support/sample_session.hpp"

namespace ronny::recording::testing {

// Writes chunks with the recording writer; returns the file's bytes.
std::vector<uint8_t> writeRecording(const std::string &path, const SessionHeader &header,
                                    const std::vector<sample::Chunk> &chunks);

// A few chunks of both directions, with known times.
std::vector<sample::Chunk> smallSession();

// A new empty directory for one test, under the build tree.
std::string scratchDirectory(const std::string &testName);

std::vector<uint8_t> readBytes(const std::string &path);
void writeBytes(const std::string &path, const std::vector<uint8_t> &bytes);

} // namespace ronny::recording::testing

#endif
