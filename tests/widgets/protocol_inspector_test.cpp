// The protocol inspector: decoded messages of both directions with time and
// fields, errors in red, the filters by direction, types and text, the type
// column's width and the raw bytes in hex.
#include <QCoreApplication>
#include <QHeaderView>
#include <QScrollBar>
#include <gtest/gtest.h>

#include "model/protocol_log.hpp"
#include "tests/support/log_cells.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/timed_events.hpp"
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
    EXPECT_EQ(inspector.typeList()->findItems(QStringLiteral("position"), Qt::MatchExactly).size(), 1);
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

namespace {
// A session's worth of both directions: 3 positions, 2 walls, 1 odometry
// from the robot; 2 drive commands and 1 set_kp from the PC.
void addMixedTraffic(ProtocolLog &log)
{
    log.add(decodedEntries(positionFrame(16, 16) + wallFrame(15, 15) + positionFrame(15, 16), 1.0, false));
    log.add(decodedEntries(packedFrame([](uint8_t *buf, size_t cap) { return ronny_pack_drive_forward(buf, cap); }) +
                               packedFrame([](uint8_t *buf, size_t cap) { return ronny_pack_set_kp(buf, cap, 100); }),
                           1.5, true));
    log.add(decodedEntries(odometryFrame(-3, 20) + wallFrame(14, 15) + positionFrame(14, 16), 2.0, false));
    log.add(decodedEntries(packedFrame([](uint8_t *buf, size_t cap) { return ronny_pack_drive_forward_right(buf, cap); }),
                           2.5, true));
}

// What the view shows in the type column, row by row.
QStringList shownTypes(const ProtocolInspector &inspector)
{
    QStringList types;
    const QAbstractItemModel *shown = inspector.table()->model();
    for (int row = 0; row < shown->rowCount(); ++row) {
        types << shown->data(shown->index(row, ProtocolLog::TypeColumn)).toString();
    }
    return types;
}

void check(ProtocolInspector &inspector, const QString &type)
{
    const auto items = inspector.typeList()->findItems(type, Qt::MatchExactly);
    ASSERT_EQ(items.size(), 1) << type.toStdString();
    items.front()->setCheckState(Qt::Checked); // as a click on the list does
}
} // namespace

TEST(ProtocolInspector, FiltersByDirectionSeveralTypesAndText)
{
    ProtocolLog log;
    ProtocolInspector inspector(log);
    addMixedTraffic(log);
    ASSERT_EQ(inspector.visibleRows(), 9);

    inspector.directionBox()->setCurrentIndex(inspector.directionBox()->findData(static_cast<int>(DirectionFilter::ToRobot)));
    EXPECT_EQ(shownTypes(inspector),
              QStringList({QStringLiteral("drive_forward"), QStringLiteral("set_kp"), QStringLiteral("drive_forward_right")}));
    inspector.setDirectionFilter(DirectionFilter::FromRobot);
    EXPECT_EQ(inspector.visibleRows(), 6);
    inspector.setDirectionFilter(DirectionFilter::Both);
    EXPECT_EQ(inspector.visibleRows(), 9);

    // Several types at once, checked in the list.
    check(inspector, QStringLiteral("position"));
    EXPECT_EQ(inspector.visibleRows(), 3);
    EXPECT_EQ(inspector.typeButton()->text(), QStringLiteral("position"));
    check(inspector, QStringLiteral("mapped_wall"));
    check(inspector, QStringLiteral("set_kp"));
    EXPECT_EQ(inspector.visibleRows(), 6);
    EXPECT_EQ(inspector.typeButton()->text(), QStringLiteral("3 types"));
    // The filters combine: those types from the PC only.
    inspector.setDirectionFilter(DirectionFilter::ToRobot);
    EXPECT_EQ(shownTypes(inspector), QStringList({QStringLiteral("set_kp")}));
    inspector.setDirectionFilter(DirectionFilter::Both);

    // Text in the fields (any case), narrowed by the checked types.
    inspector.textField()->setText(QStringLiteral("\"X\":15"));
    EXPECT_EQ(shownTypes(inspector), QStringList({QStringLiteral("mapped_wall"), QStringLiteral("position")}));
    inspector.setTypeFilter(QString()); // every type again
    EXPECT_EQ(inspector.typeButton()->text(), QStringLiteral("all types"));
    EXPECT_EQ(inspector.visibleRows(), 2);
    inspector.setTextFilter(QStringLiteral("FORWARD"));
    EXPECT_EQ(shownTypes(inspector),
              QStringList({QStringLiteral("drive_forward"), QStringLiteral("drive_forward_right")}));
    inspector.setTextFilter(QStringLiteral("0x41")); // the header column
    EXPECT_EQ(shownTypes(inspector), QStringList({QStringLiteral("odometry")}));
    inspector.setTextFilter(QString());
    EXPECT_EQ(inspector.visibleRows(), 9);
    // New rows pass the filters too.
    check(inspector, QStringLiteral("odometry"));
    log.add(decodedEntries(odometryFrame(5, 0) + positionFrame(13, 16), 3.0, false));
    EXPECT_EQ(inspector.visibleRows(), 2);
}

TEST(ProtocolInspector, TheTypeColumnFitsTheLongestTypeName)
{
    ProtocolLog log;
    ProtocolInspector inspector(log);
    inspector.resize(420, 300);
    inspector.show();
    const auto fits = [&] {
        const QFontMetrics metrics(inspector.table()->font());
        int widest = 0;
        for (const QString &type : shownTypes(inspector)) {
            widest = std::max(widest, metrics.horizontalAdvance(type));
        }
        return inspector.table()->columnWidth(ProtocolLog::TypeColumn) >= widest;
    };
    log.add(decodedEntries(positionFrame(16, 16), 1.0, false));
    EXPECT_TRUE(fits());
    addMixedTraffic(log); // drive_forward_right is the longest
    log.add(decodedEntries(QByteArray(1, '\xff'), 3.0, false)); // a decoder error's type
    EXPECT_TRUE(fits()) << inspector.table()->columnWidth(ProtocolLog::TypeColumn);
    // A larger font widens it.
    const int before = inspector.table()->columnWidth(ProtocolLog::TypeColumn);
    QFont large = inspector.font();
    large.setPointSizeF(large.pointSizeF() * 2);
    inspector.setFont(large);
    EXPECT_TRUE(fits());
    EXPECT_GT(inspector.table()->columnWidth(ProtocolLog::TypeColumn), before);
    // The user cannot drag it narrower than its text.
    EXPECT_EQ(inspector.table()->horizontalHeader()->sectionResizeMode(ProtocolLog::TypeColumn), QHeaderView::Fixed);
}

TEST(ProtocolInspector, TheTypeListHoldsEveryTypeSeenOnceAcrossBatchesAndAClear)
{
    ProtocolLog log;
    ProtocolInspector inspector(log);
    log.add(decodedEntries(positionFrame(1, 1) + positionFrame(1, 2) + wallFrame(2, 2), 1.0, false));
    log.add(decodedEntries(positionFrame(1, 3) + QByteArray(1, '\xff'), 2.0, false));
    log.clear();
    log.add(decodedEntries(positionFrame(1, 4) + manualFrame(), 3.0, true));
    QStringList listed;
    for (int i = 0; i < inspector.typeList()->count(); ++i) {
        listed << inspector.typeList()->item(i)->text();
    }
    EXPECT_EQ(listed, (QStringList{ProtocolLog::errorType(), QStringLiteral("manual_mode"),
                                   QStringLiteral("mapped_wall"), QStringLiteral("position")}));
}
