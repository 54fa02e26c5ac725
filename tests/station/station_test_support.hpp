// Helpers shared by the station tests: waiting on the Qt event loop, frames
// packed by the protocol library, and a settings file of the test's own.
#ifndef RONNY_TESTS_STATION_STATION_TEST_SUPPORT_HPP
#define RONNY_TESTS_STATION_STATION_TEST_SUPPORT_HPP

#include <QByteArray>
#include <QTemporaryDir>
#include <functional>
#include <memory>
#include <vector>

#include "link/decoded_batch.hpp"
#include "protocol/ronny_message.hpp"
#include "protocol/ronny_protocol.h"
#include "recording/timed_event.hpp"
#include "station/station_settings.hpp"

namespace ronny::station::test {

// Processes events until `done` holds or `timeoutMs` passes; returns done().
bool waitUntil(const std::function<bool()> &done, int timeoutMs = 3000);
// Processes events for `ms`.
void spin(int ms);

// Robot -> PC frames.
QByteArray positionFrame(int x, int y);
QByteArray squareFrame(int x, int y);
QByteArray wallFrame(int x, int y);
QByteArray goalFrame(int x, int y);
QByteArray autonomousFrame();
QByteArray manualFrame();
QByteArray relayFrame(const uint16_t (&mm)[RONNY_IR_COUNT]);
QByteArray odometryFrame(int distanceMm, int rotationDeg);

// Decoded events as the robot's, all at one session time: what a link hands
// the models.
std::vector<recording::TimedEvent> received(std::vector<ronny::Event> events, uint64_t timeUs = 0);
// Appends the events of one direction of a batch, without their times.
void appendEvents(const link::DecodedBatch &batch, recording::Direction direction, std::vector<ronny::Event> &out);

// Settings in an INI file inside a temporary folder that the object owns.
class TemporarySettings {
public:
    TemporarySettings();
    StationSettings &settings() { return *settings_; }
    QString path() const;
    // A second reader of the same file (what the next run would see).
    std::unique_ptr<StationSettings> reopen() const;

private:
    QTemporaryDir dir_;
    std::unique_ptr<StationSettings> settings_;
};

} // namespace ronny::station::test

#endif
