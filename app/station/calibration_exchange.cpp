#include "station/calibration_exchange.hpp"

#include "link/decoded_batch.hpp"
#include "link/link.hpp"
#include "session/session.hpp"

namespace ronny::station {

CalibrationExchange::CalibrationExchange(session::Session &session, QObject *parent)
    : QObject(parent), session_(session)
{
    overdue_.setSingleShot(true);
    overdue_.setInterval(bringup::kTransferTimeoutMs);
    connect(&overdue_, &QTimer::timeout, this, &CalibrationExchange::onOverdue);
    connect(&session_, &session::Session::linkChanged, this, &CalibrationExchange::followLink);
    followLink(session_.link());
}

void CalibrationExchange::followLink(link::Link *link)
{
    if (link_)
        disconnect(link_, nullptr, this, nullptr);
    link_ = link;
    if (link_)
        connect(link_, &link::Link::batchDecoded, this, &CalibrationExchange::onBatch);
    if (busy() && !link)
        finish(tr("the link closed"));
}

void CalibrationExchange::read()
{
    if (busy())
        return;
    comparing_ = false;
    mismatches_.clear();
    startRead();
}

void CalibrationExchange::write(const bringup::CalibrationSet &wanted)
{
    if (busy())
        return;
    wanted_ = wanted;
    comparing_ = true;
    mismatches_.clear();
    failure_.clear();
    write_.emplace(wanted);
    pump();
}

void CalibrationExchange::startRead()
{
    failure_.clear();
    readComplete_ = false;
    read_.emplace();
    pump();
}

int CalibrationExchange::done() const
{
    if (write_)
        return write_->writtenCount();
    if (read_) {
        int known = 0;
        for (bringup::CalUnit unit : bringup::kCalUnits)
            for (int field = 1; field <= bringup::fieldCount(unit); ++field)
                known += read_->values().value(unit, field) ? 1 : 0;
        return known;
    }
    return 0;
}

int CalibrationExchange::total() const
{
    if (write_)
        return write_->fieldTotal();
    return bringup::fieldCount(bringup::CalUnit::Control) + bringup::fieldCount(bringup::CalUnit::Sensor);
}

// Sends what the sequence wants sent now; moves on when it is done.
void CalibrationExchange::pump()
{
    if (write_) {
        if (write_->finished()) {
            mismatches_ = write_->mismatches();
            write_.reset();
            startRead(); // the whole block back, to compare
            return;
        }
        if (const auto frame = write_->nextFrame()) {
            if (!session_.send(QByteArray(reinterpret_cast<const char *>(frame->data()), int(frame->size()))))
                return finish(tr("the robot's link does not take commands now"));
            overdue_.start();
        }
    } else if (read_) {
        if (read_->finished()) {
            robot_ = read_->values();
            readComplete_ = read_->complete();
            for (bringup::CalUnit unit : bringup::kCalUnits)
                blockStatus_[static_cast<size_t>(unit)] = read_->blockStatus(unit);
            const QString failure = QString::fromStdString(read_->failure());
            read_.reset();
            if (comparing_ && readComplete_)
                for (const auto &mismatch : bringup::compareCalibration(wanted_, robot_))
                    mismatches_.push_back(mismatch);
            return finish(failure);
        }
        if (const auto frame = read_->nextFrame()) {
            if (!session_.send(QByteArray(reinterpret_cast<const char *>(frame->data()), int(frame->size()))))
                return finish(tr("the robot's link does not take commands now"));
            overdue_.start();
        }
    }
    emit progressed();
}

void CalibrationExchange::onBatch(const link::DecodedBatch &batch)
{
    if (!busy())
        return;
    bool answered = false;
    for (const auto &timed : batch.events) {
        if (timed.direction != recording::Direction::Received || timed.event.isError)
            continue;
        const auto readBack = bringup::readBackOf(timed.event.message);
        if (!readBack)
            continue;
        if (write_)
            answered = write_->onReadBack(*readBack) || answered;
        else if (read_)
            answered = read_->onReadBack(*readBack) || answered;
    }
    if (answered) {
        overdue_.start(); // the next answer has its own time
        pump();
    }
}

void CalibrationExchange::onOverdue()
{
    if (write_)
        write_->onTimeout();
    else if (read_)
        read_->onTimeout();
    pump();
}

void CalibrationExchange::finish(const QString &failure)
{
    overdue_.stop();
    write_.reset();
    read_.reset();
    failure_ = failure;
    emit finished();
}

} // namespace ronny::station
