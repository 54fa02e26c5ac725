// The protocol inspector: decoded messages of both directions with time and
// fields, errors in red, the filter by type and the raw bytes in hex, live
// and in replay.
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "pty_pair.hpp"
#include "recording/writer.hpp"
#include "station/main_window.hpp"
#include "station_test_support.hpp"
#include "widgets/protocol_inspector.hpp"

using namespace ronny::station;
using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::widgets;
using namespace ronny::station::test;

namespace {
QString cell(const ProtocolLog &log, int row, int column)
{
    return log.data(log.index(row, column), Qt::DisplayRole).toString();
}

std::vector<ronny::recording::TimedEvent> decodedEntries(const QByteArray &bytes, double seconds, bool sent)
{
    ronny::Decoder decoder(RONNY_DIALECT_STANDARD);
    std::vector<ronny::Event> events;
    decoder.feed(reinterpret_cast<const uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size()), events);
    std::vector<ronny::recording::TimedEvent> entries;
    for (const auto &event : events) {
        entries.push_back({sent ? ronny::recording::Direction::Sent : ronny::recording::Direction::Received,
                           static_cast<uint64_t>(seconds * 1e6), event});
    }
    return entries;
}
} // namespace

TEST(ProtocolInspector, ShowsFieldsHighlightsErrorsFiltersAndShowsHex)
{
    ProtocolLog log;
    ProtocolInspector inspector(log);
    const QByteArray frame = positionFrame(3, 4);
    log.add(decodedEntries(frame + QByteArray(1, '\xff') + wallFrame(5, 6), 1.25, false));
    log.add(decodedEntries(manualFrame(), 2.5, true));
    ASSERT_EQ(log.rowCount(), 4);

    EXPECT_EQ(cell(log, 0, ProtocolLog::TimeColumn), QStringLiteral("1.250"));
    EXPECT_EQ(cell(log, 0, ProtocolLog::DirectionColumn), QStringLiteral("rx"));
    EXPECT_EQ(cell(log, 0, ProtocolLog::TypeColumn), QStringLiteral("position"));
    EXPECT_EQ(cell(log, 0, ProtocolLog::HeaderColumn), QStringLiteral("0x%1").arg(static_cast<uint8_t>(frame[0]), 2, 16, QLatin1Char('0')));
    EXPECT_TRUE(cell(log, 0, ProtocolLog::FieldsColumn).contains(QStringLiteral("\"x\":3")));
    EXPECT_EQ(cell(log, 1, ProtocolLog::TypeColumn), ProtocolLog::errorType());
    // The log marks the error rows; the inspector draws them in red.
    EXPECT_TRUE(log.data(log.index(1, 0), ProtocolLog::IsErrorRole).toBool());
    EXPECT_FALSE(log.data(log.index(0, 0), ProtocolLog::IsErrorRole).toBool());
    const QAbstractItemModel *shown = inspector.table()->model();
    EXPECT_TRUE(shown->data(shown->index(1, 0), Qt::ForegroundRole).isValid());
    EXPECT_FALSE(shown->data(shown->index(0, 0), Qt::ForegroundRole).isValid());
    EXPECT_EQ(cell(log, 3, ProtocolLog::DirectionColumn), QStringLiteral("tx"));

    EXPECT_EQ(inspector.visibleRows(), 4);
    inspector.setTypeFilter(QStringLiteral("mapped_wall"));
    EXPECT_EQ(inspector.visibleRows(), 1);
    inspector.setTypeFilter(ProtocolLog::errorType());
    EXPECT_EQ(inspector.visibleRows(), 1);
    EXPECT_GE(inspector.typeBox()->findData(QStringLiteral("position")), 0);
    inspector.setTypeFilter(QString());
    EXPECT_EQ(inspector.visibleRows(), 4);

    inspector.table()->selectRow(0);
    EXPECT_EQ(inspector.hexLabel()->text(), QString::fromLatin1(frame.toHex(' ')));
}

TEST(ProtocolInspector, FedLiveBothWaysAndRebuiltInReplay)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    PtyPair robot;
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    robot.write(positionFrame(1, 2));
    ASSERT_TRUE(waitUntil([&] { return window.session().models().log().rowCount() == 1; }));
    window.tuningPanel()->calibrateButton()->click();
    // The sent frame comes back decoded from the link, as a recording has it.
    ASSERT_TRUE(waitUntil([&] { return window.session().models().log().rowCount() == 2; }));
    EXPECT_EQ(cell(window.session().models().log(), 1, ProtocolLog::DirectionColumn), QStringLiteral("tx"));

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("s.ronnyrec"));
    {
        ronny::recording::SessionHeader header;
        header.link = "serial";
        ronny::recording::Writer writer(path.toStdString(), header);
        const QByteArray rx = positionFrame(1, 1) + wallFrame(2, 2);
        const QByteArray tx = manualFrame();
        writer.appendAt(ronny::recording::Direction::Received, 1000000, reinterpret_cast<const uint8_t *>(rx.constData()),
                        static_cast<std::size_t>(rx.size()));
        writer.appendAt(ronny::recording::Direction::Sent, 2000000, reinterpret_cast<const uint8_t *>(tx.constData()),
                        static_cast<std::size_t>(tx.size()));
    }
    ASSERT_TRUE(window.session().openReplay(path));
    EXPECT_EQ(window.session().models().log().rowCount(), 0);
    window.session().replay()->jumpToEnd();
    ASSERT_EQ(window.session().models().log().rowCount(), 3);
    EXPECT_EQ(cell(window.session().models().log(), 2, ProtocolLog::DirectionColumn), QStringLiteral("tx"));
    EXPECT_EQ(cell(window.session().models().log(), 2, ProtocolLog::TimeColumn), QStringLiteral("2.000"));
    window.session().replay()->seek(1500000);
    EXPECT_EQ(window.session().models().log().rowCount(), 2);
}
