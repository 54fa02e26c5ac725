#include "station_test_support.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

namespace ronny::station::test {

bool waitUntil(const std::function<bool()> &done, int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    while (!done()) {
        if (timer.elapsed() > timeoutMs) {
            return done();
        }
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::usleep(500);
    }
    return true;
}

void spin(int ms)
{
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < ms) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::usleep(500);
    }
}

namespace {
template <typename Pack> QByteArray frameOf(Pack pack)
{
    uint8_t buffer[RONNY_MAX_FRAME];
    const size_t length = pack(buffer, sizeof buffer);
    return QByteArray(reinterpret_cast<const char *>(buffer), static_cast<qsizetype>(length));
}
uint8_t u8(int v) { return static_cast<uint8_t>(v); }
} // namespace

QByteArray positionFrame(int x, int y)
{
    return frameOf([=](uint8_t *b, size_t c) { return ronny_pack_position(b, c, u8(x), u8(y)); });
}
QByteArray squareFrame(int x, int y)
{
    return frameOf([=](uint8_t *b, size_t c) { return ronny_pack_mapped_square(b, c, u8(x), u8(y)); });
}
QByteArray wallFrame(int x, int y)
{
    return frameOf([=](uint8_t *b, size_t c) { return ronny_pack_mapped_wall(b, c, u8(x), u8(y)); });
}
QByteArray goalFrame(int x, int y)
{
    return frameOf([=](uint8_t *b, size_t c) { return ronny_pack_mapped_goal(b, c, u8(x), u8(y)); });
}
QByteArray autonomousFrame() { return frameOf(ronny_pack_autonomous_mode); }
QByteArray manualFrame() { return frameOf(ronny_pack_manual_mode); }
QByteArray relayFrame(const uint16_t (&mm)[RONNY_IR_COUNT])
{
    return frameOf([&](uint8_t *b, size_t c) { return ronny_pack_sensor_relay(b, c, mm); });
}
QByteArray odometryFrame(int distanceMm, int rotationDeg)
{
    return frameOf([=](uint8_t *b, size_t c) {
        return ronny_pack_odometry(b, c, static_cast<int8_t>(distanceMm), static_cast<int8_t>(rotationDeg));
    });
}

std::vector<recording::TimedEvent> received(std::vector<ronny::Event> events, uint64_t timeUs)
{
    std::vector<recording::TimedEvent> timed;
    for (ronny::Event &event : events) {
        timed.push_back({recording::Direction::Received, timeUs, std::move(event)});
    }
    return timed;
}

void appendEvents(const link::DecodedBatch &batch, recording::Direction direction, std::vector<ronny::Event> &out)
{
    for (const recording::TimedEvent &event : batch.events) {
        if (event.direction == direction) {
            out.push_back(event.event);
        }
    }
}

TemporarySettings::TemporarySettings()
    : settings_(std::make_unique<StationSettings>(
          std::make_unique<QSettings>(dir_.filePath(QStringLiteral("station.ini")), QSettings::IniFormat)))
{
}

QString TemporarySettings::path() const { return dir_.filePath(QStringLiteral("station.ini")); }

std::unique_ptr<StationSettings> TemporarySettings::reopen() const
{
    settings_->sync();
    return std::make_unique<StationSettings>(std::make_unique<QSettings>(path(), QSettings::IniFormat));
}

} // namespace ronny::station::test
