#include "tests/support/exploring_session.hpp"

#include <gtest/gtest.h>

#include "model/station_models.hpp"
#include "recording/writer.hpp"
#include "tests/support/model_snapshot.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/timed_events.hpp"

namespace ronny::test {

using recording::Direction;

std::vector<TimedChunk> exploringSession()
{
    std::vector<TimedChunk> chunks;
    uint64_t t = 50000;
    chunks.push_back({Direction::Received, t, autonomousFrame()});
    for (int step = 0; step < 40; ++step) {
        t += kStepUs;
        // A snake through the squares: one square per step, as a robot drives.
        const int row = step / 8;
        const int x = row % 2 == 0 ? 16 - step % 8 : 9 + step % 8;
        const int y = 16 + row;
        const uint16_t mm[RONNY_IR_COUNT] = {static_cast<uint16_t>(100 + step), 150, 0, 65535,
                                             static_cast<uint16_t>(300 - step)};
        chunks.push_back({Direction::Received, t, positionFrame(x, y) + squareFrame(x, y) + wallFrame(x, y + 1)});
        chunks.push_back({Direction::Received, t + 10, relayFrame(mm) + odometryFrame(20 + step % 10, step % 3)});
        if (step == 20) {
            chunks.push_back({Direction::Sent, t + 20, manualFrame()});
            chunks.push_back({Direction::Received, t + 30, goalFrame(x, y)});
        }
    }
    return chunks;
}

void writeSession(const QString &path, const std::vector<TimedChunk> &chunks)
{
    ronny::recording::SessionHeader header;
    header.link = "serial";
    header.linkSettings = {{"port", "/dev/test"}, {"baud", "115200"}};
    ronny::recording::Writer writer(path.toStdString(), header, ronny::recording::Writer::Mode::Replace);
    for (const TimedChunk &chunk : chunks) {
        ASSERT_TRUE(writer.appendAt(chunk.direction, chunk.timeUs,
                                    reinterpret_cast<const uint8_t *>(chunk.bytes.constData()),
                                    static_cast<std::size_t>(chunk.bytes.size())));
    }
}

std::string stateDecodedUpTo(const std::vector<TimedChunk> &chunks, uint64_t timeUs)
{
    ronny::Decoder decoder(RONNY_DIALECT_STANDARD);
    std::vector<ronny::Event> events;
    for (const TimedChunk &chunk : chunks) {
        if (chunk.direction == Direction::Received && chunk.timeUs <= timeUs) {
            decoder.feed(reinterpret_cast<const uint8_t *>(chunk.bytes.constData()),
                         static_cast<std::size_t>(chunk.bytes.size()), events);
        }
    }
    model::StationModels models;
    models.apply(received(events));
    return snapshotOf(models);
}

void ExploringSessionFile::SetUp()
{
    ASSERT_TRUE(dir.isValid());
    path = dir.filePath(QStringLiteral("session.ronnyrec"));
    chunks = exploringSession();
    writeSession(path, chunks);
}

} // namespace ronny::test
