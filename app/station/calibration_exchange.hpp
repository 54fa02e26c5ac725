// A robot's calibration read or written over the station's link: the paced
// sequences of ronny::bringup (one write or request at a time, each waiting
// for its read-back) driven by the Qt event loop. Frames go out through the
// session; every read-back that arrives on the link is fed in; a timer
// stands for the answer that is overdue.
#ifndef RONNY_STATION_CALIBRATION_EXCHANGE_HPP
#define RONNY_STATION_CALIBRATION_EXCHANGE_HPP

#include <QObject>
#include <QPointer>
#include <QTimer>
#include <memory>
#include <optional>

#include "bringup/calibration_transfer.hpp"

namespace ronny::link {
class Link;
struct DecodedBatch;
} // namespace ronny::link
namespace ronny::session {
class Session;
}

namespace ronny::station {

class CalibrationExchange : public QObject {
    Q_OBJECT
public:
    explicit CalibrationExchange(session::Session &session, QObject *parent = nullptr);

    // Reads both units' blocks; finished() follows.
    void read();
    // Writes the known fields of `wanted`, then reads the whole block back
    // and compares; finished() follows.
    void write(const bringup::CalibrationSet &wanted);
    bool busy() const { return read_ || write_; }

    // After finished(): what the robot holds (complete when the read was),
    // and every field that differs from what was written.
    const bringup::CalibrationSet &robotCalibration() const { return robot_; }
    bool readComplete() const { return readComplete_; }
    // The block's status each unit reported in the last read (RONNY_CALIBRATION_*).
    int blockStatus(bringup::CalUnit unit) const { return blockStatus_[static_cast<size_t>(unit)]; }
    const std::vector<bringup::FieldMismatch> &mismatches() const { return mismatches_; }
    // Why it stopped short ("the link is closed", "the sensor unit did not answer ...").
    QString failure() const { return failure_; }
    // Fields done / in all, for a progress line.
    int done() const;
    int total() const;

signals:
    void progressed();
    void finished();

private:
    void followLink(link::Link *link);
    void onBatch(const link::DecodedBatch &batch);
    void pump();
    void onOverdue();
    void startRead();
    void finish(const QString &failure);

    session::Session &session_;
    QPointer<link::Link> link_;
    QTimer overdue_;
    std::optional<bringup::CalibrationWrite> write_;
    std::optional<bringup::CalibrationRead> read_;
    bringup::CalibrationSet wanted_;
    bool comparing_ = false;
    bringup::CalibrationSet robot_;
    bool readComplete_ = false;
    int blockStatus_[2] = {RONNY_CALIBRATION_OK, RONNY_CALIBRATION_OK};
    std::vector<bringup::FieldMismatch> mismatches_;
    QString failure_;
};

} // namespace ronny::station

#endif
