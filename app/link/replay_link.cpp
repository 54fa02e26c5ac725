#include "link/replay_link.hpp"

#include <QFileInfo>
#include <algorithm>

namespace ronny::link {

namespace {
// Often enough that a 20 Hz stream looks as smooth as live.
constexpr int kTickMs = 15;
} // namespace

ReplayLink::ReplayLink(ReplayTimeline timeline, QString path, QObject *parent)
    : Link(parent), timeline_(std::move(timeline)), path_(std::move(path)), timer_(this)
{
    timer_.setInterval(kTickMs);
    connect(&timer_, &QTimer::timeout, this, &ReplayLink::tick);
}

QString ReplayLink::name() const { return tr("replay of %1").arg(QFileInfo(path_).fileName()); }

void ReplayLink::open()
{
    setState(LinkState::Open, tr("Replaying %1.").arg(QFileInfo(path_).fileName()));
}

void ReplayLink::close()
{
    pause();
    setState(LinkState::Closed, tr("Replay closed."));
}

void ReplayLink::write(const QByteArray &) {}

void ReplayLink::play()
{
    if (playing_) {
        return;
    }
    if (positionUs_ >= durationUs()) {
        seek(0); // play at the end starts again
    }
    playing_ = true;
    sinceTick_.start();
    timer_.start();
    emit playingChanged(true);
}

void ReplayLink::pause()
{
    if (!playing_) {
        return;
    }
    playing_ = false;
    timer_.stop();
    emit playingChanged(false);
}

void ReplayLink::setSpeed(double speed) { speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed); }

void ReplayLink::tick()
{
    const auto elapsedUs = static_cast<double>(sinceTick_.nsecsElapsed()) / 1000.0;
    sinceTick_.start();
    const uint64_t target = std::min<uint64_t>(durationUs(), positionUs_ + static_cast<uint64_t>(elapsedUs * speed_));
    deliverUpTo(timeline_.eventsUpTo(target));
    setPosition(target);
    if (target >= durationUs()) {
        pause();
    }
}

void ReplayLink::seek(uint64_t timeUs)
{
    timeUs = std::min(timeUs, durationUs());
    const std::size_t end = timeline_.eventsUpTo(timeUs);
    if (end < cursor_) {
        cursor_ = 0;
        emit rewound();
    }
    deliverUpTo(end);
    setPosition(timeUs);
}

void ReplayLink::stepToNextMessage()
{
    pause();
    const auto &events = timeline_.events();
    std::size_t next = cursor_;
    while (next < events.size() && events[next].direction != recording::Direction::Received) {
        ++next;
    }
    if (next == events.size()) {
        deliverUpTo(next);
        setPosition(durationUs());
        return;
    }
    deliverUpTo(next + 1);
    setPosition(std::max(positionUs_, events[next].timeUs));
}

void ReplayLink::deliverUpTo(std::size_t end)
{
    if (end <= cursor_) {
        return;
    }
    DecodedBatch batch;
    batch.receivedBytes = timeline_.receivedBytesBefore(end) - timeline_.receivedBytesBefore(cursor_);
    const auto &events = timeline_.events();
    batch.events.assign(events.begin() + static_cast<std::ptrdiff_t>(cursor_),
                        events.begin() + static_cast<std::ptrdiff_t>(end));
    cursor_ = end;
    emit batchDecoded(batch);
}

void ReplayLink::setPosition(uint64_t timeUs)
{
    positionUs_ = timeUs;
    emit positionChanged(timeUs);
}

} // namespace ronny::link
