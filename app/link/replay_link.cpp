#include "link/replay_link.hpp"

#include <QDateTime>
#include <QFileInfo>
#include <algorithm>

namespace ronny::link {

namespace {
// Often enough that a 20 Hz stream looks as smooth as live.
constexpr int kTickMs = 15;
} // namespace

std::unique_ptr<ReplayLink> ReplayLink::create(const QString &path, QString *error)
{
    std::unique_ptr<ReplayCursor> cursor = ReplayCursor::open(path, error);
    if (!cursor) {
        return nullptr;
    }
    return std::make_unique<ReplayLink>(std::move(cursor), path);
}

ReplayLink::ReplayLink(std::unique_ptr<ReplayCursor> cursor, QString path, QObject *parent)
    : Link(parent), header_(cursor->header()), path_(std::move(path)), timer_(this), seekSliceTimer_(this),
      scan_(std::make_unique<ReplayScan>(std::move(cursor)))
{
    timer_.setInterval(kTickMs);
    connect(&timer_, &QTimer::timeout, this, &ReplayLink::tick);
    seekSliceTimer_.setSingleShot(true);
    seekSliceTimer_.setInterval(0);
    connect(&seekSliceTimer_, &QTimer::timeout, this, [this] { continueSeek(); });
    connect(scan_.get(), &ReplayScan::progress, this, &ReplayLink::scanProgress);
    connect(scan_.get(), &ReplayScan::finished, this, &ReplayLink::takeScan);
}

void ReplayLink::takeScan()
{
    timeline_ = scan_->takeTimeline();
    cursor_ = scan_->takeCursor();
    emit scanned();
}

QString ReplayLink::name() const { return tr("replay of %1").arg(QFileInfo(path_).fileName()); }

QString ReplayLink::whatIsReplayed() const
{
    if (header_.startUnixUs == 0) { // a start_time that could not be read
        return tr("replay of %1, started at an unknown time").arg(QFileInfo(path_).fileName());
    }
    const QDateTime started = QDateTime::fromMSecsSinceEpoch(header_.startUnixUs / 1000);
    return tr("replay of %1, started %2").arg(QFileInfo(path_).fileName(), started.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")));
}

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
    if (playing_ || !isScanned()) {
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
    if (isSeeking()) {
        return; // the play goes on from the seek's position when it ends
    }
    const auto elapsedUs = static_cast<double>(sinceTick_.nsecsElapsed()) / 1000.0;
    sinceTick_.start();
    const uint64_t target = std::min<uint64_t>(durationUs(), positionUs_ + static_cast<uint64_t>(elapsedUs * speed_));
    deliverUpTo(target);
    setPosition(target);
    if (target >= durationUs()) {
        pause();
    }
}

void ReplayLink::seek(uint64_t timeUs)
{
    if (!isScanned()) {
        return;
    }
    timeUs = std::min(timeUs, durationUs());
    if (deliveredUs_ && *deliveredUs_ > timeUs) {
        cursor_->restart();
        deliveredUs_.reset();
        emit rewound();
    }
    seekFromUs_ = deliveredUs_.value_or(0);
    seekTargetUs_ = timeUs;
    setPosition(timeUs);
    continueSeek();
}

void ReplayLink::finishSeek()
{
    if (isSeeking()) {
        continueSeek(true);
    }
}

void ReplayLink::continueSeek(bool withoutLimit)
{
    seekSliceTimer_.stop();
    if (!isSeeking()) {
        return;
    }
    QElapsedTimer slice;
    slice.start();
    const uint64_t target = *seekTargetUs_;
    const Delivery delivery = deliverWhile(
        [target](const recording::TimedEvent &event) { return event.timeUs <= target; },
        [this, &slice, withoutLimit] { return withoutLimit || slice.elapsed() < seekSliceMs_; });
    if (delivery == Delivery::OutOfTime) {
        emit seekProgress(seekPercent());
        seekSliceTimer_.start();
        return;
    }
    seekTargetUs_.reset();
    sinceTick_.start(); // a play waiting for the seek starts from here
    emit seekFinished();
}

int ReplayLink::seekPercent() const
{
    if (!seekTargetUs_ || *seekTargetUs_ <= seekFromUs_) {
        return 0;
    }
    const double done = static_cast<double>(deliveredUs_.value_or(seekFromUs_) - seekFromUs_) /
                        static_cast<double>(*seekTargetUs_ - seekFromUs_);
    return std::clamp(static_cast<int>(done * 100.0), 0, 99);
}

void ReplayLink::stepToNextMessage()
{
    pause();
    if (!isScanned() || isSeeking()) {
        return;
    }
    bool passedReceived = false;
    const bool more = Delivery::Ended != deliverWhile([&passedReceived](const recording::TimedEvent &event) {
        if (passedReceived) {
            return false;
        }
        passedReceived = event.direction == recording::Direction::Received;
        return true;
    });
    if (!more && !passedReceived) {
        setPosition(durationUs());
        return;
    }
    setPosition(std::max(positionUs_, deliveredUs_.value_or(0)));
}

void ReplayLink::deliverUpTo(uint64_t timeUs)
{
    deliverWhile([timeUs](const recording::TimedEvent &event) { return event.timeUs <= timeUs; });
}

template <typename More, typename MayGoOn> ReplayLink::Delivery ReplayLink::deliverWhile(More more, MayGoOn mayGoOn)
{
    for (;;) {
        DecodedBatch batch;
        const recording::TimedEvent *next = cursor_->peek();
        while (next && batch.events.size() < kMaxBatchEvents && more(*next)) {
            deliveredUs_ = std::max(deliveredUs_.value_or(0), next->timeUs);
            cursor_->take(batch);
            next = cursor_->peek();
        }
        if (!batch.events.empty()) {
            emit batchDecoded(batch);
        }
        if (!next) {
            return Delivery::Ended;
        }
        if (batch.events.size() < kMaxBatchEvents) {
            return Delivery::Stopped;
        }
        if (!mayGoOn()) {
            return Delivery::OutOfTime;
        }
    }
}

void ReplayLink::setPosition(uint64_t timeUs)
{
    positionUs_ = timeUs;
    emit positionChanged(timeUs);
}

} // namespace ronny::link
