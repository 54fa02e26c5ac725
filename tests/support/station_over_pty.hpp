// A whole station (main window, session, models, link) connected to a
// pseudo-terminal that the test drives as the robot.
#ifndef RONNY_TESTS_SUPPORT_STATION_OVER_PTY_HPP
#define RONNY_TESTS_SUPPORT_STATION_OVER_PTY_HPP

#include <gtest/gtest.h>
#include <memory>

#include "station/main_window.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/temporary_settings.hpp"

namespace ronny::test {

class StationOverPty : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    // Bytes the station sent within `ms` (all chunks joined).
    QByteArray sentWithin(int ms);

    TemporarySettings settings;
    std::unique_ptr<PtyPair> robot;
    std::unique_ptr<station::MainWindow> window;
};

} // namespace ronny::test

#endif
