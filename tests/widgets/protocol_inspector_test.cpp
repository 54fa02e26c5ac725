// The protocol inspector: decoded messages of both directions with time and
// fields, errors in red, the filter by type and the raw bytes in hex.
#include <QCoreApplication>
#include <QScrollBar>
#include <gtest/gtest.h>

#include "log_cells.hpp"
#include "model/protocol_log.hpp"
#include "robot_frames.hpp"
#include "timed_events.hpp"
#include "widgets/protocol_inspector.hpp"

using namespace ronny::model;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {
std::vector<ronny::recording::TimedEvent> decodedEntries(const QByteArray &bytes, double seconds, bool sent)
{
    std::vector<ronny::recording::TimedEvent> entries;
    for (const auto &event : decodedEvents(bytes)) {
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

TEST(ProtocolInspector, FollowsNewRowsUnlessTheUserScrolledAway)
{
    ProtocolLog log;
    ProtocolInspector inspector(log);
    inspector.resize(600, 300);
    inspector.show();
    QScrollBar *bar = inspector.table()->verticalScrollBar();
    for (int i = 0; i < 200; ++i) {
        log.add(decodedEntries(positionFrame(i % 30, 1), i * 0.1, false));
    }
    QCoreApplication::processEvents();
    ASSERT_GT(bar->maximum(), 0);
    EXPECT_EQ(bar->value(), bar->maximum()); // the newest row is in view
    EXPECT_TRUE(inspector.isFollowing());

    bar->setValue(0); // the user scrolls up to read
    EXPECT_FALSE(inspector.isFollowing());
    for (int i = 0; i < 50; ++i) {
        log.add(decodedEntries(wallFrame(1, 1), 20 + i * 0.1, false));
    }
    QCoreApplication::processEvents();
    EXPECT_EQ(bar->value(), 0);

    bar->setValue(bar->maximum()); // back at the bottom: following again
    log.add(decodedEntries(goalFrame(2, 2), 30, false));
    QCoreApplication::processEvents();
    EXPECT_EQ(bar->value(), bar->maximum());
    EXPECT_EQ(inspector.table()->rowAt(inspector.table()->viewport()->height() - 2), log.rowCount() - 1);
}
