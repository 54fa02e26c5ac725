// A whole station (main window, models, link) connected to a pseudo-terminal
// that the test drives as the robot.
#ifndef RONNY_TESTS_STATION_STATION_FIXTURE_HPP
#define RONNY_TESTS_STATION_STATION_FIXTURE_HPP

#include <gtest/gtest.h>
#include <memory>

#include "pty_pair.hpp"
#include "station/main_window.hpp"
#include "station_test_support.hpp"

namespace ronny::station::test {

class StationOverPty : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    // Bytes the station sent within `ms` (all chunks joined).
    QByteArray sentWithin(int ms);

    TemporarySettings settings;
    std::unique_ptr<PtyPair> robot;
    std::unique_ptr<MainWindow> window;
};

} // namespace ronny::station::test

#endif
