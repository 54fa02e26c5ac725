// Whether the robot on a serial link speaks the other dialect: the bytes
// received are decoded a second time in the dialect not chosen, and when
// that reads them cleanly where the chosen one keeps failing, and shows
// what only the other dialect has (the 2015 robot's 2-byte odometry 0x41
// and its 'F' 'E' 'L' bus error report; the standard robot's 3-byte 0x41
// and its regulator, phase and bus reports), it says so once per link.
#ifndef RONNY_MODEL_DIALECT_CHECK_HPP
#define RONNY_MODEL_DIALECT_CHECK_HPP

#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "protocol/ronny_message.hpp"
#include "recording/timed_event.hpp"

namespace ronny::model {

class DialectCheck : public QObject {
    Q_OBJECT
public:
    // Decoder errors in the chosen dialect before anything is said.
    static constexpr int kMinErrors = 3;
    // Frames the other dialect must have read, and its errors at most one
    // in this many of the chosen one's.
    static constexpr int kMinFrames = 8;
    static constexpr int kErrorRatio = 4;

    explicit DialectCheck(QObject *parent = nullptr);
    ~DialectCheck() override;

    // A new link speaking `dialect` (nothing: no check, e.g. a replay).
    void start(std::optional<ronny_dialect> dialect);
    // What crossed the link, in order (only what the robot sent counts).
    void add(const std::vector<recording::TimedEvent> &events);

    // The other dialect, once it is the likely one.
    std::optional<ronny_dialect> suggestion() const { return suggestion_; }
    // What gave it away, in words: "2-byte odometry frames (0x41 and one
    // byte)".
    QString evidence() const { return evidence_; }

signals:
    void otherDialectLikely(ronny_dialect dialect, const QString &evidence);

private:
    void noteOtherEvent(const ronny::Event &event);
    void decide();

    std::optional<ronny_dialect> chosen_;
    std::unique_ptr<ronny::Decoder> other_;
    int chosenErrors_ = 0;
    int otherErrors_ = 0;
    int otherFrames_ = 0;
    QStringList signs_;
    std::optional<ronny_dialect> suggestion_;
    QString evidence_;
};

} // namespace ronny::model

#endif
