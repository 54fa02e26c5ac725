// Gain sets from the tuning panel, on a real data folder under a test home:
// the robot's values saved under a name as a JSON file, bad files listed as
// refused with the reason, a set loaded into the fields, and a set sent as
// its three frames and one read-back check of the robot's reports.
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTest>
#include <gtest/gtest.h>

#include "session/command_frames.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/test_home.hpp"

using namespace ronny;
using namespace ronny::station;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {
void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(bytes);
}

class GainSets : public ::testing::Test {
protected:
    void SetUp() override
    {
        folder = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("gain-sets"));
        ASSERT_TRUE(folder.startsWith(home.path())) << folder.toStdString();
        ASSERT_TRUE(QDir().mkpath(folder));
        writeFile(QDir(folder).filePath(QStringLiteral("stiff.json")),
                  R"({"name": "stiff", "kp": 6400, "kd": 4640, "trim": 4})");
        writeFile(QDir(folder).filePath(QStringLiteral("broken.json")), "{\"name\": \"broken\", \"kp\": 32");
        writeFile(QDir(folder).filePath(QStringLiteral("odd.json")), R"({"name": "odd", "kp": 3201, "kd": 4640, "trim": 0})");
        window = std::make_unique<MainWindow>(settings.settings());
        window->resize(1280, 720);
        window->show();
        window->dock(QStringLiteral("tuning"))->raise();
        bar = window->tuningPanel()->gainSets();
        window->session().openSerial(robot.slavePath(), 115200);
        ASSERT_TRUE(waitUntil([this] { return window->session().link()->state() == link::LinkState::Open; }));
        robot.collect(150); // the station asks for the settings
    }
    QByteArray sentWithin(int ms)
    {
        QByteArray all;
        for (const TimedBytes &chunk : robot.collect(ms)) {
            all += chunk.bytes;
        }
        return all;
    }

    TestHome home;
    QString folder;
    TemporarySettings settings;
    PtyPair robot;
    std::unique_ptr<MainWindow> window;
    GainSetBar *bar = nullptr;
};
} // namespace

TEST_F(GainSets, BadFilesAreListedAsRefusedWithTheReason)
{
    ASSERT_EQ(bar->files().size(), 3);
    EXPECT_EQ(bar->sets()->itemText(0), QStringLiteral("broken.json: refused"));
    EXPECT_TRUE(bar->sets()->itemData(0, Qt::ToolTipRole).toString().startsWith(QStringLiteral("not JSON:")));
    EXPECT_EQ(bar->sets()->itemText(1), QStringLiteral("odd.json: refused"));
    EXPECT_EQ(bar->sets()->itemData(1, Qt::ToolTipRole).toString(),
              QStringLiteral("\"kp\" 3201: Not a multiple of 32: try 3200 or 3232."));
    EXPECT_EQ(bar->sets()->itemText(2), QStringLiteral("stiff (KP 6400, KD 4640, trim 4)"));
    EXPECT_EQ(bar->sets()->currentIndex(), 2) << "the one that can be used is chosen";
    EXPECT_TRUE(bar->status().startsWith(QStringLiteral("Refused: broken.json: not JSON")));
}

TEST_F(GainSets, TheRobotsValuesAreSavedUnderANameAndLoadedIntoTheFields)
{
    EXPECT_FALSE(bar->saveButton()->isEnabled()) << "nothing reported yet";
    robot.write(regulatorSettingsFrame(100, 145, -3));
    QTest::mouseClick(bar->nameEdit(), Qt::LeftButton); // the keys go to the field, not to driving
    QTest::keyClicks(bar->nameEdit(), QStringLiteral("long corridors"));
    ASSERT_TRUE(waitUntil([&] { return bar->saveButton()->isEnabled(); }));
    QTest::mouseClick(bar->saveButton(), Qt::LeftButton);
    QFile saved(QDir(folder).filePath(QStringLiteral("long corridors.json")));
    ASSERT_TRUE(saved.open(QIODevice::ReadOnly)) << bar->status().toStdString();
    const QJsonObject json = QJsonDocument::fromJson(saved.readAll()).object();
    EXPECT_EQ(json.value(QStringLiteral("name")).toString(), QStringLiteral("long corridors"));
    EXPECT_EQ(json.value(QStringLiteral("kp")).toInt(), 3200);
    EXPECT_EQ(json.value(QStringLiteral("kd")).toInt(), 4640);
    EXPECT_EQ(json.value(QStringLiteral("trim")).toInt(), -3);
    EXPECT_TRUE(bar->sets()->currentText().startsWith(QStringLiteral("long corridors")));

    // Loaded: the fields hold the set's values, marked where the robot differs; nothing is sent.
    ASSERT_TRUE(bar->choose(QStringLiteral("stiff")));
    QTest::mouseClick(bar->loadButton(), Qt::LeftButton);
    EXPECT_EQ(window->tuningPanel()->kpField()->edit()->text(), QStringLiteral("6400"));
    EXPECT_EQ(window->tuningPanel()->trimField()->edit()->text(), QStringLiteral("4"));
    EXPECT_TRUE(window->tuningPanel()->kpField()->differsFromRobot());
    EXPECT_FALSE(window->tuningPanel()->kdField()->differsFromRobot());
    EXPECT_TRUE(sentWithin(150).isEmpty());
}

TEST_F(GainSets, ASetIsSentAsItsThreeValuesAndReadBackOnce)
{
    robot.write(regulatorSettingsFrame(100, 145, 0));
    ASSERT_TRUE(bar->choose(QStringLiteral("stiff")));
    QTest::mouseClick(bar->sendButton(), Qt::LeftButton);
    EXPECT_EQ(sentWithin(200), session::setKpFrame(200) + session::setKdFrame(145) + session::setMotorTrimFrame(4) +
                                   session::requestRegulatorSettingsFrame());
    EXPECT_TRUE(bar->status().contains(QStringLiteral("waiting for the robot's report")));
    // The robot reports after each change, and once more as asked.
    robot.write(regulatorSettingsFrame(200, 145, 0));
    robot.write(regulatorSettingsFrame(200, 145, 0));
    spin(100);
    EXPECT_TRUE(bar->status().contains(QStringLiteral("waiting"))) << "the trim is not confirmed yet";
    robot.write(regulatorSettingsFrame(200, 145, 4));
    ASSERT_TRUE(waitUntil([&] { return bar->status().startsWith(QStringLiteral("The robot runs")); }))
        << bar->status().toStdString();
    EXPECT_EQ(bar->status(), QStringLiteral("The robot runs \"stiff\": KP 6400, KD 4640, trim 4 (read back)."));

    // A robot that keeps another KD: said so, with what it runs.
    robot.write(regulatorSettingsFrame(100, 145, 0));
    QTest::mouseClick(bar->sendButton(), Qt::LeftButton);
    sentWithin(100);
    robot.write(regulatorSettingsFrame(200, 140, 4));
    ASSERT_TRUE(waitUntil([&] { return bar->status().contains(QStringLiteral("not confirmed")); },
                          TuningPanel::kGainSetCheckMs + 1000));
    EXPECT_EQ(bar->status(), QStringLiteral("\"stiff\" not confirmed: the robot reports KP 6400, KD 4480, trim 4, "
                                            "not KP 6400, KD 4640, trim 4."));
}
