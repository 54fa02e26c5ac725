// The guided bring-up (Robot > Bring-up...) in a real window with the
// station's built-in simulated robot of the 2015-measured profile: the test
// plays the person, with clicks on the dialog's buttons and values typed
// into its fields, and what the person would read off a tape measure or
// count on the floor is the simulator's true pose. What the robot reads back
// after the write must be what the steps computed, and close to the
// profile's own figures (resources/robots/2015-measured.txt); with that
// calibration written to fresh simulated robots of the profile, every
// bundled maze is completed.
#include <QAction>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest/QTest>
#include <QElapsedTimer>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>
#include <gtest/gtest.h>

#include "bringup/calibration_file.hpp"
#include "bringup/rotation_scale.hpp"
#include "link/sim_link.hpp"
#include "session/command_frames.hpp"
#include "sim/maze_load.hpp"
#include "sim/mission_timeline.hpp"
#include "sim/robot_profile_file.hpp"
#include "sim/simulation.hpp"
#include "station/bringup_dialog.hpp"
#include "station/bringup_motion_steps.hpp"
#include "station/bringup_sensor_steps.hpp"
#include "station/bringup_switch_step.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/maze_files.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::station;
using ronny::bringup::CalUnit;
using ronny::link::LinkState;
using ronny::link::SimLink;
using ronny::test::spin;
using ronny::test::TemporarySettings;
using ronny::test::waitUntil;

namespace {

ronny::sim::RobotProfile wizardProfile(const char *name)
{
    const auto read = ronny::sim::readRobotProfileFile(std::string(RONNY_TEST_ROBOT_DIR) + "/" + name + ".txt");
    if (!read.profile)
        throw std::runtime_error(std::string("the bundled profile ") + name + " does not load");
    return *read.profile;
}

QAction *wizardMenuAction(QMainWindow &window, const QString &menu, const QString &entry)
{
    for (QAction *top : window.menuBar()->actions())
        if (top->text() == menu && top->menu())
            for (QAction *action : top->menu()->actions())
                if (action->text() == entry)
                    return action;
    return nullptr;
}

void clickWizardButton(QAbstractButton *button)
{
    ASSERT_TRUE(button->isVisible() && button->isEnabled()) << button->text().toStdString();
    QTest::mouseClick(button, Qt::LeftButton);
}

void typeWizardValue(QSpinBox *box, int value)
{
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(value));
    QTest::keyClick(box, Qt::Key_Tab);
    ASSERT_EQ(box->value(), value);
}

// Clicks the step's row in the list on the left.
void openWizardPage(BringupDialog &dialog, const QString &title)
{
    QListWidget *list = dialog.stepList();
    for (int row = 0; row < list->count(); ++row)
        if (list->item(row)->text().endsWith(title)) {
            QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(row)).center());
            ASSERT_EQ(list->currentRow(), row);
            return;
        }
    FAIL() << "no page " << title.toStdString();
}

double wizardTrueDistanceMm(const ronny::sim::Pose &from, const ronny::sim::Pose &to)
{
    return std::hypot(to.position.x - from.position.x, to.position.y - from.position.y);
}

// The robot's true stop from the manual speed: a simulation of the same
// profile stepped by hand, driven forward at the teleop's 20 Hz for the
// coast test's run-up and stopped; from the first physics step at which
// the control unit's motor outputs leave the drive (the brake) to rest.
double wizardTrueStoppingMm(const ronny::sim::RobotProfile &profile)
{
    using ronny::sim::kMillisecond;
    std::vector<std::string> problems;
    const auto maze = ronny::sim::loadValidMaze(RONNY_TEST_MAZE_DIR "/01-straight.txt", problems);
    ronny::sim::SimulationOptions options;
    options.mode = ronny::sim::RobotMode::Manual;
    options.world.robot = profile;
    ronny::sim::Simulation simulation(*maze, options);
    simulation.step(500 * kMillisecond);
    const QByteArray forward = ronny::session::driveFrame(ronny::session::DriveCommand::Forward);
    for (int ms = 0; ms < CoastStep::kRunUpMs; ms += 50) {
        simulation.pcWrite(reinterpret_cast<const uint8_t *>(forward.constData()), static_cast<size_t>(forward.size()));
        simulation.step(50 * kMillisecond);
    }
    const int drivePwm = simulation.snapshot().leftPwm;
    const QByteArray stop = *ronny::session::stopFrame(RONNY_DIALECT_STANDARD);
    simulation.pcWrite(reinterpret_cast<const uint8_t *>(stop.constData()), static_cast<size_t>(stop.size()));
    std::optional<ronny::sim::Pose> brakeBegins;
    for (int step = 0; step < 4000; ++step) {
        simulation.step(ronny::sim::kPhysicsStep);
        if (!brakeBegins && simulation.snapshot().leftPwm != drivePwm)
            brakeBegins = simulation.world().pose();
    }
    return brakeBegins ? wizardTrueDistanceMm(*brakeBegins, simulation.world().pose()) : -1.0;
}

// A whole autonomous mission of a fresh simulated robot of `profile` whose
// calibration is first written over the PC link, as a station writes it (each
// write waits for its read-back), on the timeline of `ronny mission`.
ronny::sim::MissionReport wizardCalibratedMission(const std::filesystem::path &mazeFile,
                                                  const ronny::sim::RobotProfile &profile,
                                                  const ronny::bringup::CalibrationSet &calibration, int *written)
{
    std::vector<std::string> problems;
    const auto maze = ronny::sim::loadValidMaze(mazeFile.string(), problems);
    if (!maze)
        throw std::runtime_error("the bundled maze " + mazeFile.string() + " does not load");
    ronny::sim::SimulationOptions options;
    options.world.robot = profile;
    ronny::sim::Simulation simulation(*maze, options);
    ronny::bringup::CalibrationWrite write(calibration);
    ronny::Decoder decoder;
    ronny::sim::MissionTimeline timeline;
    for (;;) {
        if (const auto frame = write.nextFrame())
            simulation.pcWrite(*frame);
        simulation.step(ronny::sim::kMissionSlice);
        for (const auto &event : decoder.feed(simulation.pcRead()))
            if (!event.isError)
                if (const auto readBack = ronny::bringup::readBackOf(event.message))
                    write.onReadBack(*readBack);
        if (timeline.pressStartNow(simulation.now()))
            simulation.pressStart();
        const bool finished =
            simulation.mission().phase() == ronny::sim::MissionPhase::Finished || simulation.missionStopped();
        if (timeline.over(simulation.now(), finished))
            break;
    }
    *written = write.finished() && write.mismatches().empty() ? write.fieldTotal() : -1;
    return simulation.missionReport();
}

// How many bundled mazes the robot completes with the shortest path and no
// collision, each named with its outcome.
int wizardSuccessfulMazes(const ronny::sim::RobotProfile &profile, const ronny::bringup::CalibrationSet &calibration,
                          const char *label)
{
    int succeeded = 0;
    for (const auto &file : ronny::test::mazeFilesIn(RONNY_TEST_MAZE_DIR)) {
        int written = 0;
        const auto report = wizardCalibratedMission(file, profile, calibration, &written);
        EXPECT_GE(written, 0) << file.filename().string() << ": the calibration was not written";
        succeeded += report.success() ? 1 : 0;
        std::printf("%s %-26s %s (completed %d, shortest %d, collisions %d)\n", label, file.filename().string().c_str(),
                    report.success() ? "ok" : "FAILED", report.completed, report.shortestPathCorrect,
                    report.collisions);
    }
    return succeeded;
}

class BringupWizard : public ::testing::Test {
protected:
    void SetUp() override
    {
        ASSERT_TRUE(recordings.isValid());
        window.session().setRecordingDirectory(recordings.path());
        window.session().setSimulationRobot(profile);
        window.show();
        ASSERT_TRUE(window.session().openSimulation(QStringLiteral(RONNY_TEST_MAZE_DIR "/01-straight.txt")));
        ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
        sim()->setAutonomousSwitch(false); // the person's hand on the switch
        QAction *bringup = wizardMenuAction(window, tr("&Robot"), tr("&Bring-up..."));
        ASSERT_NE(bringup, nullptr);
        bringup->trigger();
        ASSERT_NE(window.bringup(), nullptr);
        ASSERT_TRUE(window.bringup()->isVisible());
        ASSERT_TRUE(waitUntil([&] { return window.bringup()->readStatus()->text().startsWith(tr("Read:")); }, 5000))
            << window.bringup()->readStatus()->text().toStdString();
    }
    static QString tr(const char *text) { return QString::fromUtf8(text); }
    SimLink *sim() { return qobject_cast<SimLink *>(window.session().link()); }
    BringupDialog &dialog() { return *window.bringup(); }
    // Waits for the step's result, passed or failed.
    bool concluded(const BringupStep *step, int timeoutMs = 5000)
    {
        return waitUntil([&] { return step->outcome().has_value(); }, timeoutMs);
    }

    QTemporaryDir recordings;
    ronny::sim::RobotProfile profile = wizardProfile("2015-measured");
    TemporarySettings settings;
    MainWindow window{settings.settings()};
};

} // namespace

TEST_F(BringupWizard, ThePersonsStepsCalibrateThe2015MeasuredRobot)
{
    EXPECT_EQ(dialog().readStatus()->text(),
              tr("Read: the control unit's block is stored, the sensor unit's stored."));

    // Which sensor is which: the page marks the sensor to cover in its
    // picture. No hand can cover a simulated sensor, so the person skips
    // the step (tests/bringup checks its arithmetic).
    auto *identity = dialog().step<IrIdentityStep>();
    openWizardPage(dialog(), identity->title());
    ASSERT_TRUE(waitUntil([&] { return identity->liveFigures()->text().startsWith(tr("left rear: ")); }));
    clickWizardButton(identity->startButton());
    EXPECT_TRUE(identity->instructions()->text().contains(tr("<b>left rear</b>")));
    const QImage picture = identity->picture()->grab().toImage();
    int markedPixels = 0;
    for (int y = 0; y < picture.height(); ++y)
        for (int x = 0; x < picture.width(); ++x)
            markedPixels += picture.pixelColor(x, y) == QColor(Qt::red) ? 1 : 0;
    EXPECT_GT(markedPixels, 50) << "the sensor to cover is drawn in red";
    EXPECT_LT(markedPixels, picture.width() * picture.height() / 20);

    // Distance: the robot stands in the start area facing the corridor.
    auto *distance = dialog().step<DistanceStep>();
    openWizardPage(dialog(), distance->title());
    clickWizardButton(distance->startButton());
    const ronny::sim::Pose beforeDrive = sim()->truePose();
    clickWizardButton(distance->driveButton());
    spin(2500); // driven, braked, standing
    const int tapeMeasureMm = static_cast<int>(std::lround(wizardTrueDistanceMm(beforeDrive, sim()->truePose())));
    typeWizardValue(distance->measuredBox(), tapeMeasureMm);
    clickWizardButton(distance->doneButton());
    ASSERT_TRUE(concluded(distance));
    ASSERT_TRUE(distance->passed()) << distance->outcome()->reason;
    std::printf("distance: %s\n", distance->outcome()->reason.c_str());

    // The coast test: the station drives and brakes. The truth is the same
    // robot's stop in a simulation stepped by hand (wizardTrueStoppingMm).
    auto *coast = dialog().step<CoastStep>();
    openWizardPage(dialog(), coast->title());
    clickWizardButton(coast->runButton());
    ASSERT_TRUE(concluded(coast));
    ASSERT_TRUE(coast->passed()) << coast->outcome()->reason;
    const double trueStoppingMm = wizardTrueStoppingMm(profile);
    std::printf("coast: %s; the body rolls %.1f mm after the brake begins\n", coast->outcome()->reason.c_str(),
                trueStoppingMm);

    // Rotation: the person holds rotate-left (20 Hz drive commands, as the
    // keyboard's) until about two full turns, and reads the angle off the floor.
    auto *rotation = dialog().step<RotationStep>();
    openWizardPage(dialog(), rotation->title());
    clickWizardButton(rotation->startButton());
    double turnedRad = 0.0;
    double lastHeading = sim()->truePose().heading;
    const auto followHeading = [&] {
        const double heading = sim()->truePose().heading;
        turnedRad += std::remainder(heading - lastHeading, 2 * M_PI);
        lastHeading = heading;
    };
    QElapsedTimer turning;
    turning.start();
    while (std::abs(turnedRad) < 2 * M_PI * 700 / 360 && turning.elapsed() < 20000) {
        window.session().send(ronny::session::driveFrame(ronny::session::DriveCommand::RotateLeft));
        for (int slice = 0; slice < 10; ++slice) {
            spin(5);
            followHeading();
        }
    }
    window.session().sendStop();
    for (int slice = 0; slice < 200; ++slice) {
        spin(5);
        followHeading();
    }
    const int protractorDegrees = static_cast<int>(std::lround(std::abs(turnedRad) * 180 / M_PI));
    typeWizardValue(rotation->angleBox(), protractorDegrees);
    clickWizardButton(rotation->doneButton());
    ASSERT_TRUE(concluded(rotation));
    ASSERT_TRUE(rotation->passed()) << rotation->outcome()->reason;
    std::printf("rotation: %s\n", rotation->outcome()->reason.c_str());

    // The encoder crossing: a short curve to the left.
    auto *crossing = dialog().step<EncoderCrossingStep>();
    openWizardPage(dialog(), crossing->title());
    clickWizardButton(crossing->startButton());
    clickWizardButton(crossing->driveButton());
    spin(1500);
    clickWizardButton(crossing->doneButton());
    ASSERT_TRUE(concluded(crossing));
    ASSERT_TRUE(crossing->passed()) << crossing->outcome()->reason;

    // The switch and the start button: the simulator's own controls are the
    // robot's switch and button.
    auto *button = dialog().step<StartButtonStep>();
    openWizardPage(dialog(), button->title());
    clickWizardButton(button->startButton());
    EXPECT_EQ(button->instructions()->text(), tr("Put the mode switch on <b>autonomous</b>. Do not touch the start button."));
    sim()->setAutonomousSwitch(true);
    ASSERT_TRUE(waitUntil([&] { return button->instructions()->text() == tr("Press the <b>start button</b>."); }, 5000))
        << button->instructions()->text().toStdString();
    sim()->pressStartButton();
    ASSERT_TRUE(concluded(button));
    ASSERT_TRUE(button->passed()) << button->outcome()->reason;
    sim()->setAutonomousSwitch(false);
    spin(300);

    // Write, read back, save.
    const ronny::bringup::CalibrationSet found = dialog().found();
    openWizardPage(dialog(), tr("Write and save"));
    BringupWritePage *page = dialog().writePage();
    const QString savedPath = page->savePath()->text();
    EXPECT_TRUE(savedPath.startsWith(recordings.path())) << savedPath.toStdString();
    clickWizardButton(page->writeButton());
    ASSERT_TRUE(waitUntil([&] { return page->status()->text().contains(tr("Saved as")); }, 8000))
        << page->status()->text().toStdString();
    EXPECT_TRUE(page->status()->text().startsWith(tr("<b>Written and read back:</b>")));

    // The robot's calibration, read again by a fresh exchange over the link.
    CalibrationExchange again(window.session());
    QSignalSpy finished(&again, &CalibrationExchange::finished);
    again.read();
    ASSERT_TRUE(finished.wait(5000));
    ASSERT_TRUE(again.readComplete()) << again.failure().toStdString();
    const ronny::bringup::CalibrationSet onRobot = again.robotCalibration();
    EXPECT_TRUE(ronny::bringup::compareCalibration(found, onRobot).empty());
    for (CalUnit unit : ronny::bringup::kCalUnits)
        for (int field = 1; field <= ronny::bringup::fieldCount(unit); ++field)
            if (found.value(unit, field)) {
                EXPECT_EQ(onRobot.value(unit, field), found.value(unit, field)) << ronny::bringup::fieldName(unit, field);
            }

    // What the steps computed is what the person's figures give, and near the
    // profile's truths: 0.857 degree per nominal unit (the body turns
    // 165 x 0.857 = 141.4/256 degree per tick, so 0x41 reports true degrees
    // and the control unit keeps one unit per degree), wheels of 0.703125 mm
    // per tick (the centre travels half of one wheel's tick: 90/256 mm), the
    // 2015 harness.
    const auto value = [&](CalUnit unit, int field) { return onRobot.value(unit, field).value_or(-1); };
    const double truePerTick =
        ronny::bringup::fieldDefault(CalUnit::Sensor, RONNY_SENSOR_CAL_ROTATION_PER_TICK) * profile.degreesPerRotationUnit;
    EXPECT_NEAR(value(CalUnit::Sensor, RONNY_SENSOR_CAL_ROTATION_PER_TICK), truePerTick, 1.5);
    EXPECT_NEAR(value(CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE), 256.0, 2.0);
    EXPECT_NEAR(value(CalUnit::Sensor, RONNY_SENSOR_CAL_DISTANCE_PER_TICK),
                256.0 * (profile.mmPerTick[0] + profile.mmPerTick[1]) / 4.0, 2.0);
    EXPECT_EQ(value(CalUnit::Sensor, RONNY_SENSOR_CAL_ENCODERS_CROSSED), profile.encodersCrossed ? 1 : 0);
    EXPECT_EQ(value(CalUnit::Control, RONNY_CONTROL_CAL_START_PRESSED_LEVEL), profile.startPressedHigh ? 1 : 0);
    // The lead: the body's stop less the speed's share (140 x 6 / 100 = 8 mm)
    // plus the odometry's step (4 mm), within the polling's and the
    // odometry's resolution.
    EXPECT_NEAR(value(CalUnit::Control, RONNY_CONTROL_CAL_BRAKE_LEAD_MM), std::max(trueStoppingMm - 8, 0.0) + 4, 5.0);
    // The skipped steps left the robot's values.
    EXPECT_EQ(value(CalUnit::Sensor, RONNY_SENSOR_CAL_TAPE_THRESHOLD), 128);
    EXPECT_EQ(value(CalUnit::Sensor, RONNY_SENSOR_CAL_RIGHT_FRONT_ON_ADC3), 0);
    std::printf("on the robot: rotation_per_tick %d (truth %.1f), rotation_units_per_degree %d, distance_per_tick %d, "
                "brake_lead_mm %d (the body stopped in %.1f mm)\n",
                value(CalUnit::Sensor, RONNY_SENSOR_CAL_ROTATION_PER_TICK), truePerTick,
                value(CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE),
                value(CalUnit::Sensor, RONNY_SENSOR_CAL_DISTANCE_PER_TICK),
                value(CalUnit::Control, RONNY_CONTROL_CAL_BRAKE_LEAD_MM), trueStoppingMm);

    // Every bundled maze, on fresh robots of the profile: with the
    // calibration the person's steps found, written over the link, each is
    // completed with the shortest path and no collision; with the defaults
    // most are not (docs/robot-profiles.md).
    const size_t mazes = ronny::test::mazeFilesIn(RONNY_TEST_MAZE_DIR).size();
    ASSERT_EQ(mazes, 13u);
    EXPECT_EQ(wizardSuccessfulMazes(profile, found, "with the bring-up's calibration:"), static_cast<int>(mazes));
#ifndef RONNY_SANITIZED_BUILD // a mission is ten times slower there: the control runs in the optimised builds
    EXPECT_LE(wizardSuccessfulMazes(profile, ronny::bringup::CalibrationSet::defaults(), "with the defaults:"),
              static_cast<int>(mazes) / 4);
#endif

    // The saved file beside the recordings holds the whole calibration.
    const auto file = ronny::bringup::readCalibrationFile(savedPath.toStdString());
    ASSERT_TRUE(file.file);
    EXPECT_TRUE(file.file->values.complete());
    EXPECT_TRUE(ronny::bringup::compareCalibration(file.file->values, onRobot).empty());
}

TEST_F(BringupWizard, ALoadedFileIsWrittenToTheRobotAndABadOneNamesItsLines)
{
    openWizardPage(dialog(), tr("Write and save"));
    BringupWritePage *page = dialog().writePage();
    const QString bad = recordings.filePath(QStringLiteral("bad.calibration"));
    {
        QFile out(bad);
        ASSERT_TRUE(out.open(QIODevice::WriteOnly));
        out.write("ronny_calibration 1\ncontrol.motor_trim 900\nsensor.tape_threshold 100\n");
    }
    page->loadPath()->setFocus();
    QTest::keyClicks(page->loadPath(), bad);
    clickWizardButton(page->loadButton());
    EXPECT_EQ(page->status()->text(),
              tr("<b>Not loaded:</b><br>") + bad + tr(":2: control.motor_trim 900 is outside -128 .. 127"));
    EXPECT_TRUE(dialog().found().empty());

    const QString good = recordings.filePath(QStringLiteral("good.calibration"));
    {
        QFile out(good);
        ASSERT_TRUE(out.open(QIODevice::WriteOnly));
        out.write("ronny_calibration 1\ncontrol.rotation_units_per_degree 299\nsensor.tape_threshold 100\n");
    }
    page->loadPath()->clear();
    QTest::keyClicks(page->loadPath(), good);
    clickWizardButton(page->loadButton());
    ASSERT_TRUE(page->status()->text().startsWith(tr("Loaded "))) << page->status()->text().toStdString();
    clickWizardButton(page->writeButton());
    ASSERT_TRUE(waitUntil([&] { return page->status()->text().contains(tr("Saved as")); }, 8000))
        << page->status()->text().toStdString();

    CalibrationExchange again(window.session());
    QSignalSpy finished(&again, &CalibrationExchange::finished);
    again.read();
    ASSERT_TRUE(finished.wait(5000));
    ASSERT_TRUE(again.readComplete());
    EXPECT_EQ(again.robotCalibration().value(CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE), 299);
    EXPECT_EQ(again.robotCalibration().value(CalUnit::Sensor, RONNY_SENSOR_CAL_TAPE_THRESHOLD), 100);
    // The rest kept the robot's own.
    EXPECT_EQ(again.robotCalibration().value(CalUnit::Control, RONNY_CONTROL_CAL_MOTOR_TRIM), 4);
    // The table shows the read-back.
    EXPECT_EQ(page->table()->item(RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE - 1, 3)->text(), tr("299"));
}

// The tape step over the link: the person forgets the tape, so both readings
// are the floor's, and the step fails and says why.
TEST_F(BringupWizard, TheTapeStepWithoutTheTapeFailsWithTheReason)
{
    auto *tape = dialog().step<TapeStep>();
    openWizardPage(dialog(), tape->title());
    EXPECT_FALSE(tape->floorButton()->isEnabled());
    clickWizardButton(tape->tapeButton());
    ASSERT_TRUE(waitUntil([&] { return tape->floorButton()->isEnabled(); }, 3000));
    EXPECT_TRUE(tape->liveFigures()->text().startsWith(tr("Latest reading of the tape sensor: ")))
        << tape->liveFigures()->text().toStdString();
    clickWizardButton(tape->floorButton());
    ASSERT_TRUE(concluded(tape, 3000));
    EXPECT_FALSE(tape->passed());
    EXPECT_NE(tape->outcome()->reason.find("the tape must read at least 20 above the floor"), std::string::npos)
        << tape->outcome()->reason;
    EXPECT_TRUE(tape->result()->text().startsWith(tr("<b>Failed:</b> "))) << tape->result()->text().toStdString();
    EXPECT_TRUE(dialog().found().empty()) << "a failed step sets nothing";
}
