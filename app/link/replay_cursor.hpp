// A replay's place in its recording: reads the file record by record as the
// replay moves on (times as they play, see recording::PlayClock), decodes
// each record once and hands the events out one by one. It holds the events
// of one record at a time and the reader's buffer, never the file, so a
// replay of any length takes the same memory. Going back means starting
// again from the first record (restart()).
#ifndef RONNY_LINK_REPLAY_CURSOR_HPP
#define RONNY_LINK_REPLAY_CURSOR_HPP

#include <QString>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "link/decoded_batch.hpp"
#include "recording/play_clock.hpp"
#include "recording/record_stream.hpp"
#include "recording/timed_decoder.hpp"

namespace ronny::link {

class ReplayCursor {
public:
    // Opens a recording at its start; nothing (and the reason in `error`)
    // when it cannot be opened or is not a readable recording.
    static std::unique_ptr<ReplayCursor> open(const QString &path, QString *error);
    ~ReplayCursor();
    ReplayCursor(const ReplayCursor &) = delete;
    ReplayCursor &operator=(const ReplayCursor &) = delete;

    const recording::SessionHeader &header() const { return header_; }
    ronny_dialect dialect() const { return dialect_; }
    // The reader: damage found so far, bytes read.
    const recording::RecordingParser &parser() const { return stream_->parser(); }

    // The next event, decoding more of the file when needed; nothing at the
    // end of the recording.
    const recording::TimedEvent *peek();
    // Moves the next event (peek() gave it) into `batch`, with the received
    // bytes read since the previous event.
    void take(DecodedBatch &batch);
    // Back to the first record (the file stays open: a replay survives the
    // file's removal).
    void restart();

    // Called with every record read (its time as it plays).
    void setRecordObserver(std::function<void(const recording::Record &)> observer) { observer_ = std::move(observer); }

    // The file's size in bytes now (0 when it cannot be known).
    uint64_t fileSize() const;

    std::size_t eventsTaken() const { return taken_; }
    // Decoded events waiting to be taken: those of the last record read.
    std::size_t eventsHeld() const { return pending_.size(); }

private:
    struct Pending {
        recording::TimedEvent event;
        int64_t receivedBytes = 0;
    };

    explicit ReplayCursor(int fd);
    // Reads the next record and decodes it; false at the end of the file.
    bool readRecord();
    void keepDecoded();

    int fd_;
    std::unique_ptr<recording::RecordStream> stream_;
    recording::SessionHeader header_;
    ronny_dialect dialect_ = RONNY_DIALECT_STANDARD;
    std::unique_ptr<recording::TimedDecoder> decoder_;
    recording::PlayClock clock_;
    std::function<void(const recording::Record &)> observer_;
    std::deque<Pending> pending_;
    std::vector<recording::TimedEvent> decoded_;
    recording::Record record_;
    int64_t unassignedBytes_ = 0; // received bytes read since the last event
    std::size_t taken_ = 0;
    bool finished_ = false;
};

} // namespace ronny::link

#endif
