// Decoder throughput on a realistic robot -> PC stream (what the
// communication unit sends: sensor relays, odometry, positions and map
// updates, with an occasional corrupt byte), in bytes per second, fed in
// 64 KiB chunks (a recording), 32-byte chunks (a serial port) and one byte
// per call. docs/protocol.md has the figures and the goals.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "protocol/ronny_protocol.h"

namespace {

using Bytes = std::vector<uint8_t>;

template <typename Pack> void append(Bytes &stream, Pack pack)
{
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = pack(frame, sizeof frame);
    stream.insert(stream.end(), frame, frame + length);
}

// About one second of link traffic per round, repeated to the given size.
Bytes realisticStream(ronny_dialect dialect, size_t size)
{
    std::mt19937 random(1);
    std::uniform_int_distribution<int> noise(-5, 5);
    std::uniform_int_distribution<int> percent(0, 99);
    Bytes stream;
    uint8_t x = 16;
    while (stream.size() < size) {
        for (int tick = 0; tick < 20; ++tick) {
            if (dialect == RONNY_DIALECT_2015) {
                if (tick % 10 == 0)
                    append(stream, [](uint8_t *b, size_t c) { return ronny_pack_odometry_2015(b, c, 100); });
            } else {
                append(stream, [&](uint8_t *b, size_t c) {
                    return ronny_pack_odometry(b, c, int8_t(10 + noise(random)), int8_t(noise(random) / 3));
                });
            }
            if (tick % 4 == 0) {
                const uint16_t mm[RONNY_IR_COUNT] = {
                    uint16_t(140 + noise(random)), uint16_t(140 + noise(random)),
                    uint16_t(138 + noise(random)), uint16_t(138 + noise(random)), 700};
                append(stream, [&](uint8_t *b, size_t c) {
                    return dialect == RONNY_DIALECT_2015 ? ronny_pack_sensor_readings(b, c, mm)
                                                         : ronny_pack_sensor_relay(b, c, mm);
                });
            }
            if (percent(random) == 0)
                stream.push_back(0xFF); // line noise: an unknown header
        }
        x = uint8_t(x == 1 ? 31 : x - 1);
        append(stream, [&](uint8_t *b, size_t c) { return ronny_pack_position(b, c, x, 16); });
        append(stream, [&](uint8_t *b, size_t c) { return ronny_pack_mapped_square(b, c, x, 16); });
        append(stream, [&](uint8_t *b, size_t c) { return ronny_pack_mapped_wall(b, c, x, 15); });
        append(stream, [&](uint8_t *b, size_t c) { return ronny_pack_mapped_wall(b, c, x, 17); });
    }
    return stream;
}

// What a consumer does at least: look at each event.
struct Tally {
    uint64_t messages = 0;
    uint64_t errors = 0;
    uint64_t fieldSum = 0;
};

void countEvent(void *context, const ronny_event *event)
{
    auto *tally = static_cast<Tally *>(context);
    if (event->kind == RONNY_EVENT_MESSAGE) {
        ++tally->messages;
        tally->fieldSum += event->frame[event->length - 1];
    } else {
        ++tally->errors;
    }
}

void decodeStream(benchmark::State &state, ronny_dialect dialect, size_t chunk)
{
    const Bytes stream = realisticStream(dialect, 1u << 20);
    Tally tally;
    for (auto _ : state) {
        ronny_decoder decoder;
        ronny_decoder_init(&decoder, dialect);
        for (size_t at = 0; at < stream.size(); at += chunk) {
            const size_t length = std::min(chunk, stream.size() - at);
            ronny_decoder_feed(&decoder, stream.data() + at, length, countEvent, &tally);
        }
        ronny_decoder_finish(&decoder, countEvent, &tally);
        benchmark::DoNotOptimize(tally);
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(stream.size()));
    state.counters["messages/s"] =
        benchmark::Counter(double(tally.messages), benchmark::Counter::kIsRate);
}

// One call per byte: what a consumer that reads a byte at a time pays.
void decodeByteByByte(benchmark::State &state, ronny_dialect dialect)
{
    const Bytes stream = realisticStream(dialect, 1u << 20);
    Tally tally;
    for (auto _ : state) {
        ronny_decoder decoder;
        ronny_decoder_init(&decoder, dialect);
        for (const uint8_t byte : stream)
            ronny_decoder_feed_byte(&decoder, byte, countEvent, &tally);
        ronny_decoder_finish(&decoder, countEvent, &tally);
        benchmark::DoNotOptimize(tally);
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(stream.size()));
    state.counters["messages/s"] =
        benchmark::Counter(double(tally.messages), benchmark::Counter::kIsRate);
}

// Offsets and counters past 4 GiB for real: the realistic stream 5,120 times
// over (5 GiB and a little), in 64 KiB chunks. Each copy ends on a frame
// boundary, so each decodes as the first: the counters must be exactly
// 5,120 times one copy's, the last event's offset exactly 5,119 copies
// beyond its offset in the first copy. About 10 s in Release: run it alone
// (--benchmark_filter=Past4GiB); the smoke test leaves it out.
struct LastOffset {
    uint64_t offset = 0;
};

void keepOffset(void *context, const ronny_event *event)
{
    static_cast<LastOffset *>(context)->offset = event->offset;
}

void BM_DecodeStandard_Past4GiB(benchmark::State &state)
{
    constexpr uint64_t kCopies = 5120;
    const Bytes stream = realisticStream(RONNY_DIALECT_STANDARD, 1u << 20);
    ronny_decoder one;
    ronny_decoder_init(&one, RONNY_DIALECT_STANDARD);
    LastOffset inOne;
    ronny_decoder_feed(&one, stream.data(), stream.size(), keepOffset, &inOne);
    for (auto _ : state) {
        ronny_decoder decoder;
        ronny_decoder_init(&decoder, RONNY_DIALECT_STANDARD);
        LastOffset last;
        for (uint64_t copy = 0; copy < kCopies; ++copy)
            for (size_t at = 0; at < stream.size(); at += 64 * 1024)
                ronny_decoder_feed(&decoder, stream.data() + at, std::min<size_t>(64 * 1024, stream.size() - at),
                                   keepOffset, &last);
        const bool exact = decoder.counters.bytes == kCopies * stream.size() &&
                           decoder.counters.messages == kCopies * one.counters.messages &&
                           decoder.counters.errors[RONNY_ERROR_UNKNOWN_HEADER] ==
                               kCopies * one.counters.errors[RONNY_ERROR_UNKNOWN_HEADER] &&
                           last.offset == (kCopies - 1) * stream.size() + inOne.offset &&
                           last.offset > (uint64_t(1) << 32);
        if (!exact)
            state.SkipWithError("counters or offsets past 4 GiB are not exact");
        state.counters["bytes_fed"] = double(decoder.counters.bytes);
        state.counters["last_offset"] = double(last.offset);
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(kCopies * stream.size()));
}

// A serial port hands over small chunks; a recording is read in big ones.
void BM_DecodeStandard_64kChunks(benchmark::State &state)
{
    decodeStream(state, RONNY_DIALECT_STANDARD, 64 * 1024);
}
void BM_DecodeStandard_32ByteChunks(benchmark::State &state)
{
    decodeStream(state, RONNY_DIALECT_STANDARD, 32);
}
void BM_Decode2015_64kChunks(benchmark::State &state)
{
    decodeStream(state, RONNY_DIALECT_2015, 64 * 1024);
}
void BM_DecodeStandard_OneBytePerCall(benchmark::State &state)
{
    decodeByteByByte(state, RONNY_DIALECT_STANDARD);
}

BENCHMARK(BM_DecodeStandard_64kChunks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeStandard_32ByteChunks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Decode2015_64kChunks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeStandard_OneBytePerCall)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeStandard_Past4GiB)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
