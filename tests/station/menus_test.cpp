// The window's menus.
#include <QApplication>
#include <QMenuBar>
#include <gtest/gtest.h>

#include "event_loop.hpp"
#include "station_over_pty.hpp"
#include "widgets/about_dialog.hpp"

using namespace ronny::test;
using namespace ronny::widgets;

namespace ronny::test {

using MainWindowMenus = StationOverPty;

TEST_F(MainWindowMenus, HelpAboutOpensTheAboutDialog)
{
    QAction *aboutAction = nullptr;
    for (QAction *action : window->menuBar()->findChildren<QAction *>())
        if (action->text() == QStringLiteral("&About Ronny Ground Station"))
            aboutAction = action;
    ASSERT_NE(aboutAction, nullptr);
    bool seen = false;
    QTimer::singleShot(0, [&seen] {
        for (QWidget *widget : QApplication::topLevelWidgets()) {
            if (auto *about = qobject_cast<AboutDialog *>(widget)) {
                seen = about->isVisible();
                about->reject();
            }
        }
    });
    aboutAction->trigger();
    EXPECT_TRUE(seen);
}

} // namespace ronny::test
