// The replay's seek bar on a recording built here with known moments: the
// marks are the recording's mission timeline, so they sit at the mode
// changes, the goal, the robot's silence and its end, the decoder error and
// the damaged record (and the phases inferred from the modes); a click anywhere on the bar moves the replay
// there, forwards and backwards, and the models show the state of that time.
#include <QFile>
#include <algorithm>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "recording/reader.hpp"
#include "session/session.hpp"
#include "tests/support/exploring_session.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/scanned_replay.hpp"
#include "widgets/replay_controls.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::test;
using namespace ronny::widgets;
using Kind = ReplayMark::Kind;
using ronny::recording::Direction;

namespace {

constexpr uint64_t kSecond = 1000000;
constexpr uint64_t kDamagedRecordUs = 9 * kSecond;

// Autonomous at 0, the goal at 1 s, manual at 2 s (reported again at 2.2 s),
// silence from 5 s to 8 s, a byte no message starts with at 8.5 s, and a
// damaged record at 9 s; positions every 0.5 s otherwise, the last at 10 s.
std::vector<TimedChunk> eventfulSession()
{
    std::vector<TimedChunk> chunks = {{Direction::Received, 0, autonomousFrame()},
                                      {Direction::Received, 1 * kSecond, goalFrame(3, 3)},
                                      {Direction::Received, 2 * kSecond, manualFrame()},
                                      {Direction::Received, 2 * kSecond + 200000, manualFrame()},
                                      {Direction::Received, 8 * kSecond + 500000, QByteArray(1, '\xff')}};
    for (uint64_t t = kSecond / 2; t <= 10 * kSecond; t += kSecond / 2) {
        if (t <= 5 * kSecond || t >= 8 * kSecond) {
            chunks.push_back({Direction::Received, t, positionFrame(2, 2)});
        }
    }
    std::stable_sort(chunks.begin(), chunks.end(), [](const TimedChunk &a, const TimedChunk &b) { return a.timeUs < b.timeUs; });
    return chunks;
}

// Changes one data byte of the record at timeUs, so its CRC no longer holds.
void damageRecordAt(const QString &path, uint64_t timeUs)
{
    const auto recording = ronny::recording::readRecordingFile(path.toStdString());
    const auto record = std::find_if(recording.records.begin(), recording.records.end(),
                                     [timeUs](const ronny::recording::Record &r) { return r.timeUs == timeUs; });
    ASSERT_NE(record, recording.records.end());
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadWrite));
    ASSERT_TRUE(file.seek(static_cast<qint64>(record->fileOffset) + 11));
    char byte = 0;
    ASSERT_TRUE(file.getChar(&byte));
    ASSERT_TRUE(file.seek(static_cast<qint64>(record->fileOffset) + 11));
    ASSERT_TRUE(file.putChar(static_cast<char>(byte ^ 0x5a)));
}

class SeekBar : public ::testing::Test {
protected:
    void SetUp() override
    {
        path = dir.filePath(QStringLiteral("eventful.ronnyrec"));
        writeSession(path, eventfulSession());
        damageRecordAt(path, kDamagedRecordUs);
        ASSERT_TRUE(openScannedReplay(session, path));
        replay = session.replay();
        controls.resize(900, 40);
        controls.attach(replay);
        controls.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&controls));
    }

    // Clicks the bar where `timeUs` is.
    void clickAt(uint64_t timeUs)
    {
        ReplaySeekBar *bar = controls.slider();
        const int x = bar->xOfValue(static_cast<int>(timeUs / 1000));
        QTest::mouseClick(bar, Qt::LeftButton, {}, QPoint(x, bar->height() / 2));
    }
    // One pixel of the bar in session time.
    uint64_t pixelUs() const
    {
        ReplaySeekBar *bar = controls.slider();
        const int span = std::max(1, bar->xOfValue(bar->maximum()) - bar->xOfValue(0));
        return replay->durationUs() / static_cast<uint64_t>(span) + 1000;
    }

    QTemporaryDir dir;
    QString path;
    Session session;
    ReplayLink *replay = nullptr;
    ReplayControls controls;
};

} // namespace

TEST_F(SeekBar, MarksTheModeChangesTheGoalTheSilenceTheDecoderErrorAndTheDamage)
{
    // The marks are the recording's mission timeline, event for event (the
    // window's event list shows the same).
    const auto &events = replay->timeline().events().events();
    ASSERT_EQ(controls.slider()->marks().size(), events.size());
    std::vector<std::pair<Kind, uint64_t>> marks;
    int missionMarks = 0;
    for (const ReplayMark &mark : controls.slider()->marks()) {
        const bool listed = std::any_of(events.begin(), events.end(), [&mark](const auto &event) {
            return event.timeUs == mark.timeUs && QString::fromStdString(event.text) == mark.text;
        });
        EXPECT_TRUE(listed) << mark.text.toStdString() << " at " << mark.timeUs;
        if (mark.kind == Kind::Mission) {
            ++missionMarks; // the phases the station infers from the modes
        } else {
            marks.emplace_back(mark.kind, mark.timeUs);
        }
    }
    EXPECT_GT(missionMarks, 0);
    std::sort(marks.begin(), marks.end(), [](const auto &a, const auto &b) { return a.second < b.second; });
    const std::vector<std::pair<Kind, uint64_t>> expected = {
        {Kind::ModeChange, 0},
        {Kind::GoalFound, 1 * kSecond},
        {Kind::ModeChange, 2 * kSecond},
        {Kind::ModeChange, 2 * kSecond + 200000},         // the report again: the timeline lists each
        {Kind::LinkLoss, 5 * kSecond},                    // silent since the last byte before the silence
        {Kind::LinkLoss, 8 * kSecond},                    // and back
        {Kind::DecoderError, 8 * kSecond + 500000},
        {Kind::Damage, kDamagedRecordUs + kSecond / 2}}; // the first record after the damage
    EXPECT_EQ(marks, expected);
    EXPECT_EQ(replay->timeline().damageCount(), 1u);
}

TEST_F(SeekBar, EachMarkSaysWhatItIsOnceAndTheDamageReadsAsOneSentence)
{
    ReplaySeekBar *bar = controls.slider();
    const auto tipAt = [bar](uint64_t timeUs) { return bar->toolTipNear(bar->xOfValue(static_cast<int>(timeUs / 1000))); };
    // Each tip names its kind once, then what the timeline says of it.
    const auto expectTip = [&tipAt](uint64_t timeUs, const QString &kind, const QString &what) {
        const QString tip = tipAt(timeUs);
        EXPECT_TRUE(tip.startsWith(kind)) << tip.toStdString();
        EXPECT_EQ(tip.count(kind), 1) << tip.toStdString();
        EXPECT_TRUE(tip.contains(what)) << tip.toStdString();
    };
    expectTip(1 * kSecond, QStringLiteral("goal found"), QStringLiteral("(3, 3)"));
    expectTip(2 * kSecond, QStringLiteral("mode change: "), QStringLiteral("manual"));
    expectTip(8 * kSecond + 500000, QStringLiteral("decoder error"), QStringLiteral("decoder error"));
    expectTip(5 * kSecond, QStringLiteral("link silent or back: "), QStringLiteral("3.0 s"));
    const QString damage = controls.damageLabel()->text();
    EXPECT_TRUE(damage.startsWith(QStringLiteral("The file is damaged at byte "))) << damage.toStdString();
    EXPECT_FALSE(damage.contains(QStringLiteral("damaged: damaged"))) << damage.toStdString();
    EXPECT_TRUE(damage.endsWith(QLatin1Char('.'))) << damage.toStdString();
}

TEST_F(SeekBar, AClickAnywhereOnTheBarMovesTheReplayThere)
{
    clickAt(6 * kSecond);
    EXPECT_NEAR(static_cast<double>(replay->positionUs()), 6e6, static_cast<double>(pixelUs()));
    EXPECT_EQ(session.models().robot().mode(), ronny::model::RobotMode::Manual);
    EXPECT_TRUE(session.models().map().goal().has_value());

    clickAt(kSecond / 2); // backwards: before the goal and the manual mode
    EXPECT_NEAR(static_cast<double>(replay->positionUs()), 5e5, static_cast<double>(pixelUs()));
    EXPECT_EQ(session.models().robot().mode(), ronny::model::RobotMode::Autonomous);
    EXPECT_FALSE(session.models().map().goal().has_value());
    EXPECT_EQ(controls.slider()->value(), static_cast<int>(replay->positionUs() / 1000));
}
