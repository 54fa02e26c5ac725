// Reading and writing a robot's calibration over the link, one message at a
// time: each write (0xCD, 0xD2) is answered by the read-back of what the
// EEPROM now holds, and the next write goes only after it (the units pace
// their read-backs; the communication unit relays both units' frames
// through one UART). A read asks one unit for its whole block (0xCE, 0xD3)
// and the other only when the first has answered every field. The
// sequences send nothing themselves: the caller sends nextFrame(), feeds
// every read-back it receives, and calls onTimeout() when an answer is
// overdue (kTransferTimeoutMs), so the station's event loop and the
// command line's poll loop drive the same logic.
#ifndef RONNY_BRINGUP_CALIBRATION_TRANSFER_HPP
#define RONNY_BRINGUP_CALIBRATION_TRANSFER_HPP

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bringup/calibration_set.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::bringup {

// A read-back of a whole sensor block takes about 0.6 s; one field a few
// tens of ms. An answer this late is lost.
constexpr int kTransferTimeoutMs = 1500;
// Asks (or writes) again this often before giving up.
constexpr int kTransferAttempts = 3;

// A field the robot does not hold as wanted.
struct FieldMismatch {
    FieldRef ref;
    std::optional<int> wanted;
    std::optional<int> got; // nothing: no answer
    int status = RONNY_CALIBRATION_OK;
};
// "control.motor_trim: wanted 4, the robot holds 3 (rejected)"
std::string describe(const FieldMismatch &mismatch);

// The read-back in an event, when it is one: its unit and fields.
struct ReadBack {
    CalUnit unit;
    CalibrationFields fields;
};
std::optional<ReadBack> readBackOf(const ronny::Message &message);

// Every field of `wanted` that `got` holds otherwise (or not at all).
std::vector<FieldMismatch> compareCalibration(const CalibrationSet &wanted, const CalibrationSet &got);

class CalibrationWrite {
public:
    explicit CalibrationWrite(const CalibrationSet &wanted);

    // The next write to send, once the previous one was answered; nothing
    // while one is awaited and when all are done.
    std::optional<std::vector<uint8_t>> nextFrame();
    // Feeds a read-back; true when it answered the awaited write.
    bool onReadBack(const ReadBack &readBack);
    // The awaited answer is overdue: the write goes again; after
    // kTransferAttempts the robot is taken as gone, and this field and all
    // that were still to come count as unanswered.
    void onTimeout();

    bool awaiting() const { return awaited_.has_value(); }
    bool finished() const { return next_ >= order_.size() && !awaited_; }
    // The robot's answers to the writes, and where they differ from the wish.
    const CalibrationSet &answered() const { return answered_; }
    const std::vector<FieldMismatch> &mismatches() const { return mismatches_; }
    // Fields written so far (answered or not).
    int writtenCount() const { return static_cast<int>(next_); }
    int fieldTotal() const { return static_cast<int>(order_.size()); }

private:
    std::vector<std::vector<uint8_t>> frames_;
    std::vector<FieldRef> order_;
    CalibrationSet wanted_;
    CalibrationSet answered_;
    std::vector<FieldMismatch> mismatches_;
    size_t next_ = 0;
    std::optional<size_t> awaited_;
    int attempts_ = 0;
    bool retrying_ = false;
};

class CalibrationRead {
public:
    CalibrationRead();

    // The request to send now: at the start, and when a unit has answered
    // every field (the other unit's); nothing while one is awaited.
    std::optional<std::vector<uint8_t>> nextFrame();
    // Feeds a read-back; true when it was one of the awaited unit's fields.
    bool onReadBack(const ReadBack &readBack);
    void onTimeout();

    bool finished() const { return unit_ >= kCalUnits.size(); }
    // Every field of both units, once finished without failure.
    bool complete() const { return finished() && failure_.empty(); }
    const CalibrationSet &values() const { return values_; }
    // The block's status each unit reported (RONNY_CALIBRATION_*).
    int blockStatus(CalUnit unit) const { return status_[static_cast<size_t>(unit)]; }
    // Why it did not complete ("the sensor unit did not answer ...").
    const std::string &failure() const { return failure_; }

private:
    bool unitComplete() const;

    CalibrationSet values_;
    size_t unit_ = 0;
    bool requested_ = false;
    int attempts_ = 0;
    int status_[2] = {RONNY_CALIBRATION_OK, RONNY_CALIBRATION_OK};
    std::string failure_;
};

} // namespace ronny::bringup

#endif
