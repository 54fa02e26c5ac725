// libFuzzer target for the firmware's two queues, each checked against a
// plain model (std::deque) after every operation the input chooses:
//  - the bus queue (whole frames, BUS_QUEUE_CAPACITY of them): pushes of
//    any length (0 and above BUS_FRAME_MAX are refused and counted), peeks
//    and pops return the oldest frame byte for byte, a full queue refuses;
//  - the byte ring (storage size 0..255 from the input; below 2 unusable):
//    puts, all-or-nothing puts and gets keep first-in first-out order, it
//    holds size - 1 bytes, and every refusal is one overflow counted.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <deque>
#include <vector>

extern "C" {
#include "core/bus/bus_queue.h"
#include "core/bus/byte_ring.h"
}

namespace {

void check(bool condition)
{
    if (!condition)
        std::abort();
}

// Reads the input a byte at a time; zeros once it is used up.
struct Input {
    const uint8_t *data;
    std::size_t size, at = 0;
    bool more() const { return at < size; }
    uint8_t next() { return at < size ? data[at++] : 0; }
};

void fuzzBusQueue(Input &in)
{
    bus_queue queue;
    bus_queue_init(&queue);
    std::deque<bus_frame> model;
    unsigned rejected = 0;
    while (in.more()) {
        const uint8_t op = in.next();
        if (op & 1) {
            const uint8_t address = in.next();
            const uint8_t length = op >> 4; // 0..15: also beyond BUS_FRAME_MAX
            uint8_t bytes[16];
            for (uint8_t i = 0; i < length; ++i)
                bytes[i] = in.next();
            const bool fits = length >= 1 && length <= BUS_FRAME_MAX && model.size() < BUS_QUEUE_CAPACITY;
            check(bus_queue_push(&queue, address, bytes, length) == (fits ? 1 : 0));
            if (fits) {
                bus_frame frame{};
                frame.address = address;
                frame.length = length;
                std::memcpy(frame.data, bytes, length);
                model.push_back(frame);
            } else {
                ++rejected;
            }
        } else {
            const bus_frame *oldest = bus_queue_peek(&queue);
            check((oldest == nullptr) == model.empty());
            bus_frame out{};
            check(bus_queue_pop(&queue, (op & 2) ? &out : nullptr) == (model.empty() ? 0 : 1));
            if (!model.empty()) {
                const bus_frame &expected = model.front();
                if (op & 2) {
                    check(out.address == expected.address && out.length == expected.length);
                    check(std::memcmp(out.data, expected.data, expected.length) == 0);
                }
                model.pop_front();
            }
        }
        check(bus_queue_count(&queue) == model.size());
        check(bus_queue_is_full(&queue) == (model.size() == BUS_QUEUE_CAPACITY ? 1 : 0));
        check(bus_queue_rejected(&queue) == std::min(rejected, 65535u));
        if (!model.empty()) {
            const bus_frame *oldest = bus_queue_peek(&queue);
            check(oldest != nullptr && oldest->address == model.front().address &&
                  oldest->length == model.front().length &&
                  std::memcmp(oldest->data, model.front().data, oldest->length) == 0);
        }
    }
}

void fuzzByteRing(Input &in)
{
    const uint8_t size = in.next();
    // One spare byte on each side shows a write outside the storage.
    std::vector<uint8_t> storage(size + 2u, 0xA5);
    byte_ring ring;
    const bool usable = size >= 2;
    check(byte_ring_init(&ring, storage.data() + 1, size) == (usable ? 1 : 0));
    const std::size_t capacity = usable ? size - 1u : 0;
    std::deque<uint8_t> model;
    unsigned overflows = 0;
    while (in.more()) {
        const uint8_t op = in.next();
        switch (op % 3) {
        case 0: {
            const uint8_t byte = in.next();
            const bool fits = model.size() < capacity;
            check(byte_ring_put(&ring, byte) == (fits ? 1 : 0));
            fits ? model.push_back(byte) : (void)++overflows;
            break;
        }
        case 1: {
            const uint8_t length = op >> 2;
            uint8_t bytes[64];
            for (uint8_t i = 0; i < length; ++i)
                bytes[i] = in.next();
            const bool fits = model.size() + length <= capacity;
            check(byte_ring_put_all(&ring, bytes, length) == (fits ? 1 : 0));
            if (fits)
                model.insert(model.end(), bytes, bytes + length);
            else
                ++overflows;
            break;
        }
        default: {
            uint8_t byte = 0;
            check(byte_ring_get(&ring, &byte) == (model.empty() ? 0 : 1));
            if (!model.empty()) {
                check(byte == model.front());
                model.pop_front();
            }
        }
        }
        check(byte_ring_count(&ring) == model.size());
        check(byte_ring_free(&ring) == capacity - model.size());
        check(ring.overflows == std::min(overflows, 65535u));
    }
    check(storage.front() == 0xA5 && storage.back() == 0xA5);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    if (size == 0)
        return 0;
    Input in{data + 1, size - 1};
    if (data[0] & 1)
        fuzzByteRing(in);
    else
        fuzzBusQueue(in);
    return 0;
}
