#include "tests/support/recording_files.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <unistd.h>

#include "protocol/ronny_protocol.h"
#include "recording/writer.hpp"

namespace ronny::recording::testing {

std::string scratchDirectory(const std::string &testName)
{
    const std::filesystem::path dir = std::filesystem::path(RONNY_RECORDING_TEST_SCRATCH) /
                                      (testName + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::vector<uint8_t> readBytes(const std::string &path)
{
    std::ifstream file(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(file), {});
}

void writeBytes(const std::string &path, const std::vector<uint8_t> &bytes)
{
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char *>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::vector<uint8_t> writeRecording(const std::string &path, const SessionHeader &header,
                                    const std::vector<sample::Chunk> &chunks)
{
    {
        Writer writer(path, header, Writer::Mode::Replace);
        for (const sample::Chunk &chunk : chunks) {
            if (!writer.appendAt(chunk.direction, chunk.timeUs, chunk.bytes.data(), chunk.bytes.size()))
                throw std::runtime_error(writer.error());
        }
    }
    return readBytes(path);
}

std::vector<sample::Chunk> smallSession()
{
    uint8_t frame[RONNY_MAX_FRAME];
    auto bytes = [&frame](std::size_t length) { return std::vector<uint8_t>(frame, frame + length); };
    const uint16_t mm[RONNY_IR_COUNT] = {120, 0, 300, 65535, 850};
    std::vector<sample::Chunk> chunks;
    chunks.push_back({Direction::Received, 100000, bytes(ronny_pack_manual_mode(frame, sizeof frame))});
    chunks.push_back({Direction::Sent, 150000, bytes(ronny_pack_drive_forward(frame, sizeof frame))});
    chunks.push_back({Direction::Received, 200000, bytes(ronny_pack_sensor_relay(frame, sizeof frame, mm))});
    chunks.push_back({Direction::Received, 250000, bytes(ronny_pack_odometry(frame, sizeof frame, 12, -3))});
    chunks.push_back({Direction::Sent, 300000, bytes(ronny_pack_set_kp(frame, sizeof frame, 100))});
    chunks.push_back({Direction::Received, 400000, bytes(ronny_pack_position(frame, sizeof frame, 16, 17))});
    return chunks;
}

} // namespace ronny::recording::testing
