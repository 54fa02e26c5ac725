// Help > About shows the one version, the Qt versions and the protocol table.
#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>

#include "version/ronny_version.h"
#include "widgets/about_dialog.hpp"

using ronny::widgets::AboutDialog;

TEST(AboutDialog, ShowsTheProjectVersionAndTheQtVersions)
{
    AboutDialog dialog;
    const QString text = dialog.summaryText();
    EXPECT_TRUE(text.contains(QStringLiteral("Ronny Ground Station " RONNY_VERSION)));
    EXPECT_TRUE(text.contains(QStringLiteral("Qt ") + QString::fromLatin1(qVersion())));
    EXPECT_TRUE(text.contains(QStringLiteral("built with Qt " QT_VERSION_STR)));
    bool shown = false;
    for (const QLabel *label : dialog.findChildren<QLabel *>())
        shown = shown || label->text() == text;
    EXPECT_TRUE(shown);
}

TEST(AboutDialog, ListsEveryProtocolTableEntryWithItsDialects)
{
    const QStringList rows = AboutDialog::protocolTableRows();
    EXPECT_TRUE(rows.contains(QStringLiteral("0x30 | position | control → pc | 3 | standard, 2015")));
    EXPECT_TRUE(rows.contains(QStringLiteral("0x41 | odometry | sensor → control | 3 | standard")));
    EXPECT_TRUE(rows.contains(QStringLiteral("0x41 | odometry | sensor → control | 2 | 2015")));
    EXPECT_TRUE(rows.contains(QStringLiteral("0xb0 | sensor_relay | comm → pc | 11 | standard, 2015")));
    EXPECT_TRUE(rows.contains(QStringLiteral("0xc9 | set_motor_trim | pc → control | 2 | standard, 2015")));
}
