// What the station remembers between runs.
#include <gtest/gtest.h>

#include "station/main_window.hpp"
#include "temporary_settings.hpp"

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
    EXPECT_FALSE(temporary.reopen()->windowState().isEmpty());
    EXPECT_FALSE(temporary.reopen()->windowGeometry().isEmpty());
}
