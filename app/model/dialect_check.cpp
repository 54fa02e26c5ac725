#include "model/dialect_check.hpp"

namespace ronny::model {

namespace {
ronny_dialect otherThan(ronny_dialect dialect)
{
    return dialect == RONNY_DIALECT_2015 ? RONNY_DIALECT_STANDARD : RONNY_DIALECT_2015;
}

// What a message of the other dialect tells about the robot; empty when the
// message is common to both.
QString signOf(const ronny::Message &message)
{
    switch (ronny::idOf(message)) {
    case RONNY_MSG_ODOMETRY_2015:
        return QObject::tr("2-byte odometry frames (0x41 and one byte)");
    case RONNY_MSG_COMM_ERROR_REPORT:
        return QObject::tr("the 2015 bus error report 'F' 'E' 'L'");
    case RONNY_MSG_ODOMETRY:
        return QObject::tr("3-byte odometry frames (0x41, distance, rotation)");
    case RONNY_MSG_REGULATOR_SETTINGS:
    case RONNY_MSG_MISSION_PHASE:
    case RONNY_MSG_BUS_HEALTH:
        return QObject::tr("reports only the standard robot sends (0x36, 0x37, 0xB1)");
    default:
        return {};
    }
}
} // namespace

DialectCheck::DialectCheck(QObject *parent) : QObject(parent) {}

DialectCheck::~DialectCheck() = default;

void DialectCheck::start(std::optional<ronny_dialect> dialect)
{
    chosen_ = dialect;
    other_ = dialect ? std::make_unique<ronny::Decoder>(otherThan(*dialect)) : nullptr;
    chosenErrors_ = 0;
    otherErrors_ = 0;
    otherFrames_ = 0;
    signs_.clear();
    suggestion_.reset();
    evidence_.clear();
}

void DialectCheck::add(const std::vector<recording::TimedEvent> &events)
{
    if (!other_ || suggestion_) {
        return;
    }
    std::vector<ronny::Event> decoded;
    for (const recording::TimedEvent &timed : events) {
        if (timed.direction != recording::Direction::Received) {
            continue;
        }
        chosenErrors_ += timed.event.isError ? 1 : 0;
        // The bytes as they came: every frame and every byte an error skipped.
        other_->feed(timed.event.frame.data(), timed.event.frame.size(), decoded);
    }
    for (const ronny::Event &event : decoded) {
        noteOtherEvent(event);
    }
    decide();
}

void DialectCheck::noteOtherEvent(const ronny::Event &event)
{
    if (event.isError) {
        ++otherErrors_;
        return;
    }
    ++otherFrames_;
    const QString sign = signOf(event.message);
    if (!sign.isEmpty() && !signs_.contains(sign)) {
        signs_ << sign;
    }
}

void DialectCheck::decide()
{
    const bool chosenFails = chosenErrors_ >= kMinErrors;
    const bool otherReads = otherFrames_ >= kMinFrames && otherErrors_ * kErrorRatio <= chosenErrors_;
    if (chosenFails && otherReads && !signs_.isEmpty()) {
        suggestion_ = otherThan(*chosen_);
        evidence_ = signs_.join(QStringLiteral(", "));
        emit otherDialectLikely(*suggestion_, evidence_);
    }
}

} // namespace ronny::model
