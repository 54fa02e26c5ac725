// One record's bytes: building them (writer) and recognising them (parser).
#ifndef RONNY_RECORDING_RECORD_ENCODING_HPP
#define RONNY_RECORDING_RECORD_ENCODING_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "recording/record.hpp"

namespace ronny::recording {

// Appends one record of 1 to format::kMaxRecordData bytes to out.
void encodeRecord(std::vector<uint8_t> &out, Direction direction, uint64_t timeUs,
                  const uint8_t *data, std::size_t length);

// What the bytes at some position are.
struct RecordScan {
    enum class Status {
        Complete, // a whole, intact record: `record` and `size` are set
        Invalid,  // not a record: `reason` says why
        NeedMore  // could be a record, but `available` ends before it does
    };
    Status status = Status::NeedMore;
    std::size_t size = 0; // bytes of the record (Complete), or that it needs (NeedMore)
    std::string reason;   // for Invalid
    Record record;        // for Complete (fileOffset and followsDamage unset)
};

// Examines the record that would start at data[0], reading at most `available` bytes.
RecordScan scanRecord(const uint8_t *data, std::size_t available);

} // namespace ronny::recording

#endif
