// What the station remembers between runs.
#include <QGuiApplication>
#include <QScreen>
#include <gtest/gtest.h>

#include "station/main_window.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::station;
using namespace ronny::test;

TEST(StationSettings, DefaultsAndLayout)
{
    TemporarySettings temporary;
    EXPECT_EQ(temporary.settings().tuning().kp, QStringLiteral("3200"));
    EXPECT_EQ(temporary.settings().tuning().kd, QStringLiteral("4640"));
    EXPECT_EQ(temporary.settings().tuning().trim, QStringLiteral("0"));
    EXPECT_EQ(temporary.settings().lastBaud(), 115200);
    {
        MainWindow window(temporary.settings());
        window.resize(900, 700);
        window.show();
        window.close(); // saves the layout
    }
    // Kept for this screen's size, not for another's.
    const QSize screen = QGuiApplication::primaryScreen()->availableGeometry().size();
    EXPECT_FALSE(temporary.reopen()->windowState(screen).isEmpty());
    EXPECT_FALSE(temporary.reopen()->windowGeometry(screen).isEmpty());
    EXPECT_TRUE(temporary.reopen()->windowState(screen + QSize(1, 0)).isEmpty());
}
