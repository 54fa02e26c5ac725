// The tuning fields as the user met them: the station remembered
// 3232, 4000 and -5 while the robot runs 3200, 4640 and 4. The fields take
// the robot's values, a typed value that differs is marked until the robot
// runs it, error texts move no other control, and a replay shows the
// recording's values at its clock, read-only.
#include <QDir>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "recording/writer.hpp"
#include "session/command_frames.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny;
using namespace ronny::station;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {
class TuningFields : public ::testing::Test {
protected:
    void SetUp() override
    {
        settings.settings().setTuning(TuningValues{QStringLiteral("3232"), QStringLiteral("4000"), QStringLiteral("-5")});
        window = std::make_unique<MainWindow>(settings.settings());
        window->resize(1280, 720);
        window->show();
        window->dock(QStringLiteral("tuning"))->raise();
        panel = window->tuningPanel();
    }
    void openRobot()
    {
        window->session().openSerial(robot.slavePath(), 115200);
        ASSERT_TRUE(waitUntil([this] { return window->session().link()->state() == link::LinkState::Open; }));
        robot.collect(150); // the station asks for the settings
    }

    TemporarySettings settings;
    PtyPair robot;
    std::unique_ptr<MainWindow> window;
    TuningPanel *panel = nullptr;
};

// Where each control of the panel is, in the window.
std::vector<QRect> controlPlaces(const TuningPanel *panel, const QWidget *window)
{
    std::vector<QRect> places;
    for (const QWidget *control : panel->findChildren<QWidget *>()) {
        if (qobject_cast<const QAbstractButton *>(control) || qobject_cast<const QLineEdit *>(control) ||
            qobject_cast<const QComboBox *>(control)) {
            places.push_back(QRect(control->mapTo(window, QPoint(0, 0)), control->size()));
        }
    }
    return places;
}
} // namespace

TEST_F(TuningFields, TheFieldsStartFromTheRobotsValuesAndMarkWhatDiffers)
{
    EXPECT_EQ(panel->kpField()->edit()->text(), QStringLiteral("3232")); // before any report: what was sent last
    openRobot();
    robot.write(regulatorSettingsFrame(100, 145, 4));
    ASSERT_TRUE(waitUntil([&] { return panel->trimField()->edit()->text() == QStringLiteral("4"); }));
    EXPECT_EQ(panel->kpField()->edit()->text(), QStringLiteral("3200"));
    EXPECT_EQ(panel->kdField()->edit()->text(), QStringLiteral("4640"));
    for (TuningField *field : {panel->kpField(), panel->kdField(), panel->trimField()}) {
        EXPECT_FALSE(field->differsFromRobot());
        EXPECT_TRUE(field->differenceMark()->text().isEmpty());
    }

    // The user types another KP: marked, the others not.
    QLineEdit *kp = panel->kpField()->edit();
    kp->selectAll();
    QTest::keyClicks(kp, QStringLiteral("3264"));
    EXPECT_EQ(panel->kpField()->differenceMark()->text(), QStringLiteral("\u2260 robot"));
    EXPECT_EQ(panel->kpField()->differenceMark()->toolTip(),
              QStringLiteral("3264 is typed; the robot runs 3200. Send to change it."));
    EXPECT_TRUE(panel->kdField()->differenceMark()->text().isEmpty());
    EXPECT_TRUE(window->grab().save(QStringLiteral(RONNY_TEST_OUTPUT_DIR "/tuning-1280x720.png")));
    // A report of the old values does not overwrite what the user typed.
    robot.write(regulatorSettingsFrame(100, 145, 4));
    spin(150);
    EXPECT_EQ(kp->text(), QStringLiteral("3264"));

    QTest::keyClick(kp, Qt::Key_Return);
    const QByteArray sent = robot.readAvailable() + [&] {
        QByteArray more;
        for (const auto &chunk : robot.collect(150)) {
            more += chunk.bytes;
        }
        return more;
    }();
    EXPECT_EQ(sent, session::setKpFrame(102));
    EXPECT_FALSE(panel->kpField()->differenceMark()->text().isEmpty()) << "sent, not yet run";
    robot.write(regulatorSettingsFrame(102, 145, 4));
    ASSERT_TRUE(waitUntil([&] { return panel->kpField()->differenceMark()->text().isEmpty(); }));
    EXPECT_EQ(kp->text(), QStringLiteral("3264"));
    // Following the robot again: a later change (another station, a reset) shows.
    robot.write(regulatorSettingsFrame(100, 145, 4));
    ASSERT_TRUE(waitUntil([&] { return kp->text() == QStringLiteral("3200"); }));
}

TEST_F(TuningFields, ErrorTextsMoveNoOtherControl)
{
    openRobot();
    robot.write(regulatorSettingsFrame(100, 145, 4));
    ASSERT_TRUE(waitUntil([&] { return panel->kpField()->edit()->text() == QStringLiteral("3200"); }));
    spin(50);
    const std::vector<QRect> before = controlPlaces(panel, window.get());
    ASSERT_GT(before.size(), 8u);
    QLineEdit *kp = panel->kpField()->edit();
    for (const char *typed : {"abc", "3201", "99999", "", "-32"}) {
        kp->selectAll();
        QTest::keyClicks(kp, QString::fromLatin1(typed));
        if (*typed == '\0') {
            QTest::keyClick(kp, Qt::Key_Backspace);
        }
        QTest::keyClick(kp, Qt::Key_Return); // refused: says why
        spin(20);
        EXPECT_FALSE(panel->kpField()->isAccepted()) << typed;
        EXPECT_EQ(controlPlaces(panel, window.get()), before) << "after typing \"" << typed << "\": "
                                                             << panel->kpField()->message().toStdString();
    }
    // The robot line growing ("sent, not yet confirmed; robot reported ...") moves nothing either.
    QLineEdit *kd = panel->kdField()->edit();
    kd->selectAll();
    QTest::keyClicks(kd, QStringLiteral("4608"));
    QTest::keyClick(kd, Qt::Key_Return);
    ASSERT_TRUE(waitUntil([&] { return panel->robotText(model::TuningValue::Kd).contains(QStringLiteral("not yet confirmed")); }));
    EXPECT_EQ(controlPlaces(panel, window.get()), before);
}

TEST_F(TuningFields, AReplayShowsTheRecordingsValuesAtItsClockReadOnly)
{
    QTemporaryDir folder;
    const QString path = QDir(folder.path()).filePath(QStringLiteral("tuned.ronnyrec"));
    {
        recording::SessionHeader header;
        header.link = "serial";
        recording::Writer writer(path.toStdString(), header, recording::Writer::Mode::Replace);
        const auto append = [&](uint64_t timeUs, const QByteArray &frame) {
            ASSERT_TRUE(writer.appendAt(recording::Direction::Received, timeUs,
                                        reinterpret_cast<const uint8_t *>(frame.constData()),
                                        static_cast<std::size_t>(frame.size())));
        };
        append(1'000'000, regulatorSettingsFrame(100, 145, 4));
        append(3'000'000, regulatorSettingsFrame(200, 150, -2));
        append(5'000'000, positionFrame(1, 1));
    }
    ASSERT_TRUE(openScannedReplay(window->session(), path));
    link::ReplayLink *replay = window->session().replay();
    ASSERT_NE(replay, nullptr);
    QLineEdit *kp = panel->kpField()->edit();
    EXPECT_TRUE(kp->isReadOnly());
    EXPECT_TRUE(kp->text().isEmpty()) << "nothing reported at 0 s: " << kp->text().toStdString();
    EXPECT_FALSE(panel->kpField()->sendButton()->isEnabled());
    const auto at = [&](uint64_t timeUs) {
        replay->seek(timeUs);
        replay->finishSeek();
        QCoreApplication::processEvents();
    };
    at(2'000'000);
    EXPECT_EQ(kp->text(), QStringLiteral("3200"));
    EXPECT_EQ(panel->kdField()->edit()->text(), QStringLiteral("4640"));
    EXPECT_EQ(panel->trimField()->edit()->text(), QStringLiteral("4"));
    at(4'000'000);
    EXPECT_EQ(kp->text(), QStringLiteral("6400"));
    EXPECT_EQ(panel->kdField()->edit()->text(), QStringLiteral("4800"));
    EXPECT_EQ(panel->trimField()->edit()->text(), QStringLiteral("-2"));
    EXPECT_TRUE(panel->kpField()->differenceMark()->text().isEmpty());
    at(500'000); // back before the first report
    EXPECT_TRUE(kp->text().isEmpty());
    // Typing into a replay's field changes nothing.
    QTest::keyClicks(kp, QStringLiteral("999"));
    EXPECT_TRUE(kp->text().isEmpty());

    // After the replay the fields are the live robot's again.
    window->session().close();
    QCoreApplication::processEvents();
    EXPECT_FALSE(kp->isReadOnly());
}
