#include "bringup/calibration_transfer.hpp"

namespace ronny::bringup {

std::string describe(const FieldMismatch &mismatch)
{
    const std::string key = std::string(calUnitName(mismatch.ref.unit)) + "." + fieldName(mismatch.ref.unit, mismatch.ref.field);
    const std::string wanted = mismatch.wanted ? std::to_string(*mismatch.wanted) : "nothing";
    if (!mismatch.got)
        return key + ": wanted " + wanted + ", the robot did not answer";
    std::string text = key + ": wanted " + wanted + ", the robot holds " + std::to_string(*mismatch.got);
    if (mismatch.status != RONNY_CALIBRATION_OK)
        text += std::string(" (") + ronny_calibration_status_name(static_cast<unsigned>(mismatch.status)) + ")";
    return text;
}

std::optional<ReadBack> readBackOf(const ronny::Message &message)
{
    switch (ronny::idOf(message)) {
    case RONNY_MSG_CONTROL_CALIBRATION:
        return ReadBack{CalUnit::Control, ronny::as<RONNY_MSG_CONTROL_CALIBRATION>(message)};
    case RONNY_MSG_SENSOR_CALIBRATION:
        return ReadBack{CalUnit::Sensor, ronny::as<RONNY_MSG_SENSOR_CALIBRATION>(message)};
    default:
        return std::nullopt;
    }
}

std::vector<FieldMismatch> compareCalibration(const CalibrationSet &wanted, const CalibrationSet &got)
{
    std::vector<FieldMismatch> mismatches;
    for (CalUnit unit : kCalUnits)
        for (int field = 1; field <= fieldCount(unit); ++field) {
            const auto want = wanted.value(unit, field);
            if (want && got.value(unit, field) != want)
                mismatches.push_back({{unit, field}, want, got.value(unit, field), RONNY_CALIBRATION_OK});
        }
    return mismatches;
}

static std::vector<uint8_t> writeFrame(FieldRef ref, int value)
{
    if (ref.unit == CalUnit::Control) {
        ronny::Msg<RONNY_MSG_WRITE_CONTROL_CALIBRATION> write;
        write.field = ref.field;
        write.value = value;
        return ronny::encode(write);
    }
    ronny::Msg<RONNY_MSG_WRITE_SENSOR_CALIBRATION> write;
    write.field = ref.field;
    write.value = value;
    return ronny::encode(write);
}

static std::vector<uint8_t> requestFrame(CalUnit unit)
{
    if (unit == CalUnit::Control)
        return ronny::encode(ronny::Msg<RONNY_MSG_REQUEST_CONTROL_CALIBRATION>{});
    return ronny::encode(ronny::Msg<RONNY_MSG_REQUEST_SENSOR_CALIBRATION>{});
}

CalibrationWrite::CalibrationWrite(const CalibrationSet &wanted) : wanted_(wanted)
{
    for (CalUnit unit : kCalUnits)
        for (int field = 1; field <= fieldCount(unit); ++field)
            if (const auto value = wanted.value(unit, field)) {
                order_.push_back({unit, field});
                frames_.push_back(writeFrame({unit, field}, *value));
            }
}

std::optional<std::vector<uint8_t>> CalibrationWrite::nextFrame()
{
    if (awaited_ || next_ >= order_.size())
        return std::nullopt;
    attempts_ = retrying_ ? attempts_ + 1 : 1;
    retrying_ = false;
    awaited_ = next_++;
    return frames_[*awaited_];
}

bool CalibrationWrite::onReadBack(const ReadBack &readBack)
{
    if (!awaited_)
        return false;
    const FieldRef ref = order_[*awaited_];
    if (readBack.unit != ref.unit || readBack.fields.field != ref.field)
        return false;
    answered_.set(ref.unit, ref.field, readBack.fields.value);
    const auto wanted = wanted_.value(ref);
    if (readBack.fields.status != RONNY_CALIBRATION_OK || readBack.fields.value != wanted)
        mismatches_.push_back({ref, wanted, readBack.fields.value, readBack.fields.status});
    awaited_.reset();
    return true;
}

void CalibrationWrite::onTimeout()
{
    if (!awaited_)
        return;
    if (attempts_ < kTransferAttempts) {
        // The next nextFrame() sends the same write again.
        --next_;
        awaited_.reset();
        retrying_ = true;
        return;
    }
    // A robot that did not answer three times is not there (or not
    // listening): the rest is not written, each counts as unanswered.
    for (size_t index = *awaited_; index < order_.size(); ++index)
        mismatches_.push_back({order_[index], wanted_.value(order_[index]), std::nullopt, RONNY_CALIBRATION_OK});
    next_ = order_.size();
    awaited_.reset();
}

CalibrationRead::CalibrationRead() = default;

bool CalibrationRead::unitComplete() const
{
    const CalUnit unit = kCalUnits[unit_];
    for (int field = 1; field <= fieldCount(unit); ++field)
        if (!values_.value(unit, field))
            return false;
    return true;
}

std::optional<std::vector<uint8_t>> CalibrationRead::nextFrame()
{
    if (finished() || requested_)
        return std::nullopt;
    requested_ = true;
    ++attempts_;
    return requestFrame(kCalUnits[unit_]);
}

bool CalibrationRead::onReadBack(const ReadBack &readBack)
{
    if (finished() || readBack.unit != kCalUnits[unit_])
        return false;
    const int field = readBack.fields.field;
    // Every read-back carries the block's status.
    status_[unit_] = readBack.fields.status;
    if (field == static_cast<int>(RONNY_CALIBRATION_BLOCK_FIELD))
        return true;
    if (field < 1 || field > fieldCount(readBack.unit))
        return false;
    values_.set(readBack.unit, field, readBack.fields.value);
    if (unitComplete()) {
        ++unit_;
        requested_ = false;
        attempts_ = 0;
    }
    return true;
}

void CalibrationRead::onTimeout()
{
    if (finished() || !requested_)
        return;
    if (attempts_ < kTransferAttempts) {
        requested_ = false; // asked again by the next nextFrame()
        return;
    }
    failure_ = std::string("the ") + calUnitName(kCalUnits[unit_]) + " unit did not answer every field (" +
               std::to_string(kTransferAttempts) + " requests)";
    unit_ = kCalUnits.size();
}

} // namespace ronny::bringup
