// Decoder throughput on a realistic robot -> PC stream (what the
// communication unit sends: sensor relays, odometry, positions and map
// updates, with an occasional corrupt byte), in bytes per second.
// Goal (issue 2): at least 100 MB/s on one core.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "ronny_protocol.h"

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

BENCHMARK(BM_DecodeStandard_64kChunks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeStandard_32ByteChunks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Decode2015_64kChunks)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
