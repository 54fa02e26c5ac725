// Decodes the messages of a recording with their session time and direction.
// Received and sent bytes are two separate streams with a decoder each, so a
// frame never mixes bytes of both directions. An event's time is that of the
// record holding its header byte.
#ifndef RONNY_RECORDING_TIMED_DECODER_HPP
#define RONNY_RECORDING_TIMED_DECODER_HPP

#include <cstdint>
#include <map>
#include <vector>

#include "protocol/ronny_message.hpp"
#include "recording/record.hpp"
#include "recording/timed_event.hpp"

namespace ronny::recording {

class TimedDecoder {
public:
    explicit TimedDecoder(ronny_dialect dialect = RONNY_DIALECT_STANDARD);

    // Decodes one record's bytes; appends the events they complete. A record
    // that follows damage first ends the frames the damage cut (reported as
    // truncated), so bytes on both sides of a gap never form one frame.
    void feed(const Record &record, std::vector<TimedEvent> &out);

    // The end of the recording: frames still incomplete are reported.
    void finish(std::vector<TimedEvent> &out);

    const ronny_decoder_counters &counters(Direction direction) const;

private:
    // One direction's byte stream.
    struct Stream {
        explicit Stream(ronny_dialect dialect) : decoder(dialect) {}
        Decoder decoder;
        uint64_t end = 0;                   // stream offset after the last byte fed
        std::map<uint64_t, uint64_t> times; // stream offset where a record starts -> its time
    };

    Stream &streamOf(Direction direction);
    void stampEvents(Direction direction, std::vector<Event> &events, std::vector<TimedEvent> &out);
    uint64_t timeAt(const Stream &stream, uint64_t offset) const;
    static void forgetOldRecords(Stream &stream);

    Stream received_;
    Stream sent_;
    std::vector<Event> scratch_;
};

} // namespace ronny::recording

#endif
