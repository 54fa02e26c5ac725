// What the station remembers of each port, over real pseudo-terminals: a
// typed port that opened joins the port list and is the next start's
// default, one that failed is neither; the dialect is chosen in the
// connection bar and remembered for its port; bytes of the 2015 robot on a
// standard link make the station say so and offer to switch, and switching
// reopens the port in the 2015 dialect, which reads them cleanly.
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>
#include <numeric>

#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;

namespace {
// Opens `port` as a user does: typed into the Robot field, then Open.
void openTyped(MainWindow &window, const QString &port)
{
    window.connectionBar()->portBox()->lineEdit()->setText(port);
    QTest::mouseClick(window.connectionBar()->openButton(), Qt::LeftButton);
}

bool isOpen(MainWindow &window)
{
    return window.session().link() && window.session().link()->state() == LinkState::Open;
}

// One second of the 2015 robot as its comm unit sent it: the sensor
// readings (0x40, five big-endian millimetre values), odometry as 0x41 and
// one byte of distance, and now and then the 'F' 'E' 'L' bus error report.
QByteArray secondOf2015Robot()
{
    QByteArray bytes;
    for (int i = 0; i < 5; ++i) {
        bytes += QByteArray::fromHex("4000c800d2012c013603e8");
        bytes += QByteArray::fromHex("4105");
        bytes += QByteArray::fromHex("4106");
    }
    bytes += QByteArray("FEL\x2a", 4);
    return bytes;
}

qint64 decoderErrors(MainWindow &window)
{
    const auto &errors = window.session().models().stats().totals().errors;
    return std::accumulate(errors.begin(), errors.end(), qint64{0});
}
} // namespace

TEST(PortMemory, ATypedPortThatOpenedIsListedAndTheDefaultAndOneThatFailedIsNeither)
{
    TemporarySettings settings;
    PtyPair robot;
    QTemporaryDir dir;
    const QString missing = dir.filePath(QStringLiteral("rfcomm9"));
    {
        MainWindow window(settings.settings());
        window.show();
        openTyped(window, robot.slavePath());
        ASSERT_TRUE(waitUntil([&] { return isOpen(window); }));
        EXPECT_GE(window.connectionBar()->portBox()->findText(robot.slavePath()), 0);
        QTest::mouseClick(window.connectionBar()->closeButton(), Qt::LeftButton);
        openTyped(window, missing);
        ASSERT_TRUE(waitUntil([&] { return window.openFailureBanner()->isVisible(); }));
        window.close();
    }
    MainWindow next(settings.settings());
    EXPECT_EQ(next.connectionBar()->portText(), robot.slavePath());
    EXPECT_GE(next.connectionBar()->portBox()->findText(robot.slavePath()), 0);
    EXPECT_LT(next.connectionBar()->portBox()->findText(missing), 0);
    EXPECT_EQ(settings.reopen()->recentPorts(), QStringList{robot.slavePath()});
}

TEST(PortMemory, The2015RobotOnAStandardLinkIsRecognisedAndTheSwitchIsRemembered)
{
    TemporarySettings settings;
    PtyPair robot;
    {
        MainWindow window(settings.settings());
        window.show();
        ASSERT_EQ(window.connectionBar()->dialect(), RONNY_DIALECT_STANDARD);
        openTyped(window, robot.slavePath());
        ASSERT_TRUE(waitUntil([&] { return isOpen(window); }));
        for (int second = 0; second < 3 && !window.dialectNotice()->isVisible(); ++second) {
            robot.write(secondOf2015Robot());
            spin(200);
        }
        ASSERT_TRUE(waitUntil([&] { return window.dialectNotice()->isVisible(); }));
        const QString said = window.dialectNotice()->text();
        EXPECT_TRUE(said.contains(QStringLiteral("2015"))) << said.toStdString();
        EXPECT_TRUE(said.contains(QStringLiteral("2-byte odometry frames"))) << said.toStdString();
        EXPECT_TRUE(said.contains(QStringLiteral("'F' 'E' 'L'"))) << said.toStdString();
        EXPECT_GT(decoderErrors(window), 0);

        QTest::mouseClick(window.dialectNotice()->switchButton(), Qt::LeftButton);
        ASSERT_TRUE(waitUntil([&] { return isOpen(window) && window.session().linkDialect() == RONNY_DIALECT_2015; }));
        EXPECT_EQ(window.connectionBar()->dialect(), RONNY_DIALECT_2015);
        EXPECT_FALSE(window.dialectNotice()->isVisible());
        spin(100);
        const qint64 errorsBefore = decoderErrors(window);
        robot.write(secondOf2015Robot());
        ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().totalDistanceMm() >= 55; }))
            << window.session().models().robot().totalDistanceMm();
        EXPECT_EQ(decoderErrors(window), errorsBefore); // read cleanly now
        EXPECT_FALSE(window.dialectNotice()->isVisible());
        window.close();
    }
    EXPECT_EQ(settings.reopen()->dialectOf(robot.slavePath()), RONNY_DIALECT_2015);
    // The next start: the port comes with its dialect; another port keeps its own.
    MainWindow next(settings.settings());
    EXPECT_EQ(next.connectionBar()->portText(), robot.slavePath());
    EXPECT_EQ(next.connectionBar()->dialect(), RONNY_DIALECT_2015);
    next.show();
    next.connectionBar()->setDialect(RONNY_DIALECT_STANDARD);
    PtyPair other;
    openTyped(next, other.slavePath());
    ASSERT_TRUE(waitUntil([&] { return isOpen(next); }));
    EXPECT_EQ(next.session().linkDialect(), RONNY_DIALECT_STANDARD);
    next.connectionBar()->portBox()->lineEdit()->setText(robot.slavePath());
    EXPECT_EQ(next.connectionBar()->dialect(), RONNY_DIALECT_2015);
}
