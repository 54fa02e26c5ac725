// What the window shows when the robot's link goes quiet, is yanked and
// comes back, and when the user closes it and opens another: the status bar
// says quiet/lost with the age of the last message, the values are drawn
// stale, a banner says lost and back, the plot leaves a gap over the
// outage, and a new opening starts an empty session.
#include <QCheckBox>
#include <QImage>
#include <map>
#include <gtest/gtest.h>

#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/stable_port_name.hpp"
#include "tests/support/temporary_settings.hpp"
#include "widgets/link_banner.hpp"
#include "widgets/palette_colours.hpp"
#include "widgets/recording_notice.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::station;
using namespace ronny::test;
using ronny::widgets::SensorPlot;

namespace {
const uint16_t kMm[RONNY_IR_COUNT] = {100, 110, 120, 130, 400};

// Sends sensor data at the robot's 5 Hz for `ms`.
void streamSensors(PtyPair &robot, int ms)
{
    for (int elapsed = 0; elapsed < ms; elapsed += 200) {
        robot.write(relayFrame(kMm));
        spin(200);
    }
}
// The colour most of a widget's pixels have: its background.
QColor backgroundOf(QWidget &widget)
{
    const QImage image = widget.grab().toImage();
    std::map<QRgb, int> counts;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            ++counts[image.pixel(x, y)];
        }
    }
    auto most = counts.begin();
    for (auto each = counts.begin(); each != counts.end(); ++each) {
        most = each->second > most->second ? each : most;
    }
    return QColor::fromRgb(most->first);
}

// Every notice of a problem is drawn in one colour, the lost link's, with
// readable text.
void expectProblemNoticesInOneColour(MainWindow &window, QWidget &lostBanner)
{
    auto *recording = window.findChild<ronny::widgets::RecordingNotice *>();
    ASSERT_NE(recording, nullptr);
    window.openFailureBanner()->showMessage(QStringLiteral("Could not open the port."));
    recording->showFailure(QStringLiteral("No space left on device"));
    spin(20);
    const QColor lost = backgroundOf(lostBanner);
    EXPECT_EQ(backgroundOf(*window.openFailureBanner()).name(), lost.name());
    EXPECT_EQ(backgroundOf(*recording).name(), lost.name());
    EXPECT_GE(ronny::widgets::contrastRatio(lost, lostBanner.palette().color(QPalette::WindowText)), 7.0);
    EXPECT_GT(lost.red(), lost.green() + 20); // red: a problem
    window.openFailureBanner()->hide();
    recording->hide();
}
} // namespace

TEST(LinkHealthView, QuietAndLostAreShownStaleWithAGapAndABanner)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.show();
    auto *banner = window.findChild<ronny::widgets::LinkBanner *>();
    ASSERT_NE(banner, nullptr);
    StablePortName port;
    auto robot = std::make_unique<PtyPair>();
    port.pointAt(robot->slavePath());
    window.session().openSerial(port.path(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));

    robot->write(squareFrame(16, 16) + positionFrame(16, 16));
    streamSensors(*robot, 1000);
    EXPECT_TRUE(window.linkStatusBar()->healthText().startsWith(QStringLiteral("live · last message")))
        << window.linkStatusBar()->healthText().toStdString();
    EXPECT_FALSE(window.sensorPanel()->showsStale());
    EXPECT_FALSE(window.mapPanel()->view()->showsStaleRobot());
    EXPECT_TRUE(banner->isHidden());

    // Silence: quiet, drawn stale with the age.
    ASSERT_TRUE(waitUntil([&] { return window.linkStatusBar()->healthText().startsWith(QStringLiteral("quiet")); }, 2000));
    EXPECT_TRUE(window.sensorPanel()->showsStale());
    EXPECT_TRUE(window.sensorPanel()->staleText().contains(QStringLiteral("quiet"))) 
        << window.sensorPanel()->staleText().toStdString();
    EXPECT_FALSE(window.sensorPanel()->drawing()->isEnabled()); // drawn with the disabled (grey) colours
    EXPECT_TRUE(window.mapPanel()->view()->showsStaleRobot());
    EXPECT_TRUE(banner->isHidden()); // quiet is not lost

    // Yanked.
    robot->close();
    port.remove();
    ASSERT_TRUE(waitUntil([&] { return window.linkStatusBar()->healthText().startsWith(QStringLiteral("lost")); }, 3000));
    EXPECT_FALSE(banner->isHidden());
    EXPECT_TRUE(banner->text().contains(QStringLiteral("Link lost"))) << banner->text().toStdString();
    EXPECT_TRUE(banner->text().contains(QStringLiteral("the device disappeared"))) << banner->text().toStdString();
    EXPECT_TRUE(window.sensorPanel()->staleText().contains(QStringLiteral("lost")));
    expectProblemNoticesInOneColour(window, *banner);
    spin(600);

    // Back.
    auto newRobot = std::make_unique<PtyPair>();
    port.pointAt(newRobot->slavePath());
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }, 6000));
    EXPECT_TRUE(banner->text().contains(QStringLiteral("Link back"))) << banner->text().toStdString();
    streamSensors(*newRobot, 1000);
    EXPECT_FALSE(window.sensorPanel()->showsStale());
    EXPECT_FALSE(window.mapPanel()->view()->showsStaleRobot());
    EXPECT_TRUE(window.linkStatusBar()->healthText().startsWith(QStringLiteral("live")));

    // The plot's IR lines stop before the outage and start again after it.
    const SensorHistory &history = window.session().models().history();
    ASSERT_FALSE(history.outages().empty());
    const SensorHistory::Outage outage = history.outages().back();
    EXPECT_GT(outage.to - outage.from, 1.0);
    SensorPlot *plot = window.sensorPlotPanel()->plot();
    const auto lines = plot->lines(RONNY_IR_FRONT, {history.firstTime(), history.lastTime()}, 2000);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_DOUBLE_EQ(lines[0].back().x(), outage.from);
    EXPECT_DOUBLE_EQ(lines[1].front().x(), outage.to);
}

TEST(LinkHealthView, ANewOpeningStartsAnEmptySessionAndTheMapIsKeptOrClearedAsChosen)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.show();
    PtyPair robot;
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    robot.write(squareFrame(16, 16) + relayFrame(kMm));
    // With the station's requests for the robot's settings and phase.
    const int opening = openingRequestRows();
    ASSERT_TRUE(waitUntil([&] { return window.protocolInspector()->table()->model()->rowCount() == opening + 2; }));

    window.connectionBar()->closeButton()->click();
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    ASSERT_TRUE(waitUntil([&] { return window.protocolInspector()->table()->model()->rowCount() == opening; }));
    EXPECT_EQ(window.session().models().log().entry(0).direction, ronny::recording::Direction::Sent);
    EXPECT_TRUE(window.sensorPlotPanel()->plot()->lines(0, {0, 100}, 500).empty());
    EXPECT_EQ(window.sensorPanel()->drawing()->distanceText(RONNY_IR_FRONT), QStringLiteral("no reading yet"));
    EXPECT_EQ(window.session().models().map().cell(QPoint(16, 16)), CellState::Drivable);

    window.mapPanel()->keepMapBox()->click(); // off: a new link clears the map
    window.connectionBar()->closeButton()->click();
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    EXPECT_EQ(window.session().models().map().cell(QPoint(16, 16)), CellState::Unexplored);
    // The choice is remembered.
    MainWindow again(settings.settings());
    EXPECT_FALSE(again.mapPanel()->keepMapBox()->isChecked());
}
