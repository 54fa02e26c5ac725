#include "tests/support/long_session.hpp"

#include "recording/writer.hpp"
#include "tests/support/robot_frames.hpp"

namespace ronny::test {

namespace {
constexpr uint64_t kTickUs = 100000; // 10 Hz: the odometry rate
} // namespace

int writeLongSession(const QString &path, int minutes)
{
    ronny::recording::SessionHeader header;
    header.link = "serial";
    header.linkSettings = {{"port", "/dev/rfcomm0"}, {"baud", "115200"}};
    ronny::recording::Writer writer(path.toStdString(), header, ronny::recording::Writer::Mode::Replace);
    int records = 0;
    const auto put = [&](ronny::recording::Direction direction, uint64_t timeUs, const QByteArray &bytes) {
        writer.appendAt(direction, timeUs, reinterpret_cast<const uint8_t *>(bytes.constData()),
                        static_cast<std::size_t>(bytes.size()));
        ++records;
    };
    const uint64_t ticks = static_cast<uint64_t>(minutes) * 60 * 10;
    for (uint64_t tick = 0; tick < ticks; ++tick) {
        const uint64_t t = tick * kTickUs;
        const int i = static_cast<int>(tick);
        put(ronny::recording::Direction::Received, t, odometryFrame(20 + i % 7, i % 5 - 2));
        if (tick % 2 == 0) {
            const uint16_t mm[RONNY_IR_COUNT] = {static_cast<uint16_t>(80 + i % 200), static_cast<uint16_t>(120 + i % 150),
                                                 static_cast<uint16_t>(i % 50 == 0 ? 0 : 200), 65535,
                                                 static_cast<uint16_t>(100 + (i * 7) % 900)};
            put(ronny::recording::Direction::Received, t + 50, relayFrame(mm));
        }
        if (tick % 10 == 0) {
            const int step = i / 10;
            const int x = 8 + step % 17;
            const int y = 8 + (step / 17) % 17;
            put(ronny::recording::Direction::Received, t + 70, positionFrame(x, y) + squareFrame(x, y));
        }
        if (tick % 20 == 0) {
            put(ronny::recording::Direction::Sent, t + 90, manualFrame());
        }
    }
    return records;
}

uint64_t writeFullLinkSession(const QString &path, qint64 bytes)
{
    constexpr uint64_t kRecordUs = 20000;
    constexpr qsizetype kRecordBytes = 230; // 20 ms of 115200 baud
    ronny::recording::SessionHeader header;
    header.link = "serial";
    header.linkSettings = {{"port", "/dev/rfcomm0"}, {"baud", "115200"}};
    ronny::recording::Writer writer(path.toStdString(), header, ronny::recording::Writer::Mode::Replace);
    const auto put = [&writer](ronny::recording::Direction direction, uint64_t timeUs, const QByteArray &frames) {
        writer.appendAt(direction, timeUs, reinterpret_cast<const uint8_t *>(frames.constData()),
                        static_cast<std::size_t>(frames.size()));
    };
    uint64_t t = 0;
    for (uint64_t record = 0; static_cast<qint64>(writer.bytesWritten()) < bytes; ++record, t += kRecordUs) {
        const int i = static_cast<int>(record % 100000);
        QByteArray frames;
        if (record % 50 == 0) {
            const int step = static_cast<int>(record / 50);
            const int x = 8 + step % 17;
            const int y = 8 + (step / 17) % 17;
            frames += positionFrame(x, y) + squareFrame(x, y);
        }
        if (record % 3000 == 0) {
            frames += (record / 3000) % 2 ? manualFrame() : autonomousFrame();
        }
        for (int k = 0; frames.size() < kRecordBytes; ++k) {
            const uint16_t mm[RONNY_IR_COUNT] = {static_cast<uint16_t>(80 + (i + k) % 200),
                                                 static_cast<uint16_t>(120 + i % 150), 200, 65535,
                                                 static_cast<uint16_t>(100 + (i * 7 + k) % 900)};
            frames += odometryFrame(20 + (i + k) % 7, (i + k) % 5 - 2) + relayFrame(mm);
        }
        put(ronny::recording::Direction::Received, t, frames);
        if (record % 100 == 0) {
            put(ronny::recording::Direction::Sent, t + 10000, manualFrame());
        }
    }
    return t - kRecordUs;
}

} // namespace ronny::test
