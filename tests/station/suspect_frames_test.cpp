// Frames a lost byte turns into impossible readings, from a robot on a
// pseudo-terminal: counted as suspect in the status bar, marked in the
// inspector, absent from the sensor panel, the map and the plot's scale,
// and every byte of them in the recording.
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "recording/reader.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/session_files.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;

TEST(SuspectFrames, AreCountedMarkedKeptOutOfTheViewsAndRecorded)
{
    QTemporaryDir sessions;
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.show();
    window.session().setRecordingDirectory(sessions.path());
    PtyPair robot;
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));

    const uint16_t real[RONNY_IR_COUNT] = {100, 110, 120, 130, 400};
    const uint16_t corrupt[RONNY_IR_COUNT] = {100, 110, 120, 130, 45056};
    const QByteArray bytes = positionFrame(16, 16) + relayFrame(real) + odometryFrame(5, 0) + relayFrame(corrupt) +
                             positionFrame(1, 30) + relayFrame(real);
    robot.write(bytes);
    // The six frames and the requests sent on opening.
    ASSERT_TRUE(waitUntil([&] { return window.session().models().log().rowCount() == 6 + openingRequestRows(); }));
    ASSERT_TRUE(waitUntil([&] { return window.linkStatusBar()->suspectText() == QStringLiteral("suspect frames: 2"); }))
        << window.linkStatusBar()->suspectText().toStdString();

    EXPECT_EQ(window.sensorPanel()->drawing()->distanceText(RONNY_IR_FRONT), QStringLiteral("400 mm"));
    EXPECT_EQ(window.sensorPanel()->distanceDrivenText(), QStringLiteral("5 mm (0.01 m)"));
    EXPECT_EQ(window.session().models().map().robot(), QPoint(16, 16));
    EXPECT_LT(window.sensorPlotPanel()->plot()->irAxisMaximum(), 1000); // not 46000

    // The inspector marks the row and says why.
    const QAbstractItemModel *rows = window.protocolInspector()->table()->model();
    int corruptRow = 0;
    while (corruptRow < rows->rowCount() &&
           !rows->index(corruptRow, ronny::model::ProtocolLog::FieldsColumn).data().toString().contains(QStringLiteral("45056"))) {
        ++corruptRow;
    }
    ASSERT_LT(corruptRow, rows->rowCount());
    const QString fields = rows->index(corruptRow, ronny::model::ProtocolLog::FieldsColumn).data().toString();
    EXPECT_TRUE(fields.contains(QStringLiteral("suspect: front 45056 mm"))) << fields.toStdString();
    EXPECT_TRUE(rows->index(corruptRow, 0).data(Qt::BackgroundRole).isValid());
    EXPECT_FALSE(rows->index(corruptRow - 1, 0).data(Qt::BackgroundRole).isValid());

    // The recording keeps every byte.
    ASSERT_TRUE(waitUntil([&] { return !window.session().recordingPath().isEmpty(); }));
    const std::string path = window.session().recordingPath().toStdString();
    ASSERT_TRUE(waitUntil([&] {
        return bytesOf(ronny::recording::readRecordingFile(path), ronny::recording::Direction::Received) == bytes;
    }));
}
