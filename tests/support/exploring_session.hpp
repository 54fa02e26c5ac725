// A scripted session of a robot exploring, written as a recording, and the
// state its received bytes give when decoded up to a time: the reference the
// replay tests compare against.
#ifndef RONNY_TESTS_SUPPORT_EXPLORING_SESSION_HPP
#define RONNY_TESTS_SUPPORT_EXPLORING_SESSION_HPP

#include <QByteArray>
#include <QString>
#include <QTemporaryDir>
#include <cstdint>
#include <string>
#include <gtest/gtest.h>
#include <vector>

#include "recording/record.hpp"

namespace ronny::test {

constexpr uint64_t kStepUs = 100000; // one record every 0.1 s

struct TimedChunk {
    recording::Direction direction;
    uint64_t timeUs;
    QByteArray bytes;
};

// Mode, positions, squares, walls, sensor relays and odometry, and a drive
// command the station sent.
std::vector<TimedChunk> exploringSession();
// Writes the chunks as a session file (a serial link's header).
void writeSession(const QString &path, const std::vector<TimedChunk> &chunks);
// The robot's bytes up to timeUs through a fresh decoder into fresh models.
std::string stateDecodedUpTo(const std::vector<TimedChunk> &chunks, uint64_t timeUs);

// A fixture with the exploring session written to a temporary folder.
class ExploringSessionFile : public ::testing::Test {
protected:
    void SetUp() override;

    QTemporaryDir dir;
    QString path;
    std::vector<TimedChunk> chunks;
};

} // namespace ronny::test

#endif
