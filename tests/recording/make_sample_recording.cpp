// Writes the sample recording (resources/recordings/sample-session.ronnyrec)
// with the recording writer: `make_sample_recording OUTPUT`.
#include <cstdio>
#include <exception>

#include "recording/writer.hpp"
#include "tests/support/sample_session.hpp"

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_sample_recording OUTPUT\n");
        return 2;
    }
    using namespace ronny::recording;
    try {
        Writer writer(argv[1], sample::sessionHeader(), Writer::Mode::Replace);
        for (const sample::Chunk &chunk : sample::sessionChunks()) {
            if (!writer.appendAt(chunk.direction, chunk.timeUs, chunk.bytes.data(), chunk.bytes.size())) {
                std::fprintf(stderr, "make_sample_recording: %s\n", writer.error().c_str());
                return 1;
            }
        }
        std::printf("%s: %llu bytes\n", argv[1], static_cast<unsigned long long>(writer.bytesWritten()));
    } catch (const std::exception &error) {
        std::fprintf(stderr, "make_sample_recording: %s\n", error.what());
        return 1;
    }
    return 0;
}
