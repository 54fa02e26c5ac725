// The window's menus.
#include <QApplication>
#include <QMenuBar>
#include <gtest/gtest.h>

#include "tests/support/event_loop.hpp"
#include "tests/support/station_over_pty.hpp"
#include "widgets/about_dialog.hpp"
#include "widgets/keyboard_help_dialog.hpp"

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

TEST_F(MainWindowMenus, HelpKeyboardShortcutsListsTheDriveKeysAndTheStop)
{
    QAction *shortcuts = nullptr;
    for (QAction *action : window->menuBar()->findChildren<QAction *>())
        if (action->text() == QStringLiteral("&Keyboard shortcuts"))
            shortcuts = action;
    ASSERT_NE(shortcuts, nullptr);
    QStringList keys;
    QTimer::singleShot(0, [&keys] {
        for (QWidget *widget : QApplication::topLevelWidgets()) {
            if (auto *help = qobject_cast<KeyboardHelpDialog *>(widget); help && help->isVisible()) {
                for (int row = 0; row < help->table()->rowCount(); ++row)
                    keys << help->table()->item(row, 0)->text() + QStringLiteral(": ") +
                                help->table()->item(row, 1)->text();
                help->reject();
            }
        }
    });
    shortcuts->trigger();
    const QString all = keys.join(QLatin1Char('\n'));
    for (const char *expected : {"W or Up: drive forward", "S or Down: drive backward", "A or Left: drive rotate left",
                                 "D or Right: drive rotate right", "Q: drive forward left", "E: drive forward right",
                                 "Esc: Stop", "Space: Stop",
                                 // The gamepad's dead-man and Stop button, by their places on the pad.
                                 "Gamepad: hold the right shoulder button (RB, R1, R): the dead-man",
                                 "Gamepad: the left stick: drive", "Gamepad: the right face button (B, circle, A): Stop"}) {
        EXPECT_TRUE(all.contains(QLatin1String(expected))) << expected << " not in:\n" << all.toStdString();
    }
}

} // namespace ronny::test
