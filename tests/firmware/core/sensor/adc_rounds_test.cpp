// The sensor unit's ADC round scheduling (adc_rounds.h), driven as the
// chip's main loop drives it: one pass per millisecond against an ADC that
// needs some time for a round.
#include <gtest/gtest.h>

#include <vector>

#include "core/sensor/adc_rounds.h"

namespace {

// An ADC whose round is complete `latency_passes` main-loop passes after it
// was started (0: at once, before the next take).
struct FakeAdc {
    int latency_passes = 1;
    bool running = false;
    int passes_left = 0;
    int starts = 0;
    int restarts_in_flight = 0; // starts while a round was still running or not taken
    bool result_waiting = false;
    uint16_t next_value = 300;

    static void start(void *context)
    {
        auto *adc = static_cast<FakeAdc *>(context);
        if (adc->running || adc->result_waiting)
            adc->restarts_in_flight++;
        adc->starts++;
        adc->running = true;
        adc->result_waiting = false;
        adc->passes_left = adc->latency_passes;
        if (adc->passes_left == 0)
            adc->finish();
    }

    static int take(void *context, sensor_samples *samples)
    {
        auto *adc = static_cast<FakeAdc *>(context);
        if (!adc->result_waiting)
            return 0;
        adc->result_waiting = false;
        for (uint16_t &value : samples->ir_adc)
            value = adc->next_value;
        samples->reflectance_adc = 100;
        adc->next_value++;
        return 1;
    }

    // One main-loop pass of time: the conversion goes on in the background.
    void elapse()
    {
        if (running && --passes_left <= 0)
            finish();
    }

    void finish()
    {
        running = false;
        result_waiting = true;
    }
};

struct Bus {
    std::vector<std::vector<uint8_t>> readings;
    static int send(void *context, uint8_t, const uint8_t *frame, uint8_t length)
    {
        if (frame[0] == RONNY_HDR_SENSOR_READINGS)
            static_cast<Bus *>(context)->readings.emplace_back(frame, frame + length);
        return 1;
    }
};

class AdcRoundsTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        sensor_unit_outputs outputs{&bus, &Bus::send, nullptr};
        sensor_unit_init(&unit, &outputs, 0);
        adc_round_port port{&adc, &FakeAdc::start, &FakeAdc::take};
        adc_rounds_init(&rounds, &port);
    }

    // The chip's main loop for a while, one pass per millisecond.
    int run(uint32_t from_ms, uint32_t to_ms)
    {
        int handed = 0;
        for (uint32_t now = from_ms; now < to_ms; ++now) {
            handed += adc_rounds_pass(&rounds, &unit, now);
            adc.elapse();
        }
        return handed;
    }

    FakeAdc adc;
    Bus bus;
    sensor_unit unit{};
    adc_rounds rounds{};
};

TEST_F(AdcRoundsTest, TwentyFiveReadingsASecond)
{
    EXPECT_EQ(run(0, 1000), 25);
    EXPECT_EQ(bus.readings.size(), 25u);
    EXPECT_EQ(adc.restarts_in_flight, 0);
    EXPECT_EQ(rounds.taken, 25u);
}

// However long a round takes within the 40 ms period, none is lost.
TEST_F(AdcRoundsTest, NoRoundIsLostWhateverTheConversionTime)
{
    for (int latency : {0, 1, 2, 5, 20, 39}) {
        SCOPED_TRACE(latency);
        SetUp();
        adc = FakeAdc{};
        adc.latency_passes = latency;
        bus.readings.clear();
        EXPECT_EQ(run(0, 1000), 25);
        EXPECT_EQ(adc.restarts_in_flight, 0);
        EXPECT_LE(rounds.started - rounds.taken, 1u);
    }
}

// A round slower than the period is never restarted: each one started is
// taken, and the next starts on the next point of the 40 ms grid.
TEST_F(AdcRoundsTest, ASlowRoundIsFinishedNotRestarted)
{
    adc.latency_passes = 50;
    const int handed = run(0, 1000);
    EXPECT_EQ(adc.restarts_in_flight, 0);
    EXPECT_EQ(static_cast<uint32_t>(handed), rounds.taken);
    EXPECT_GE(handed, 12);
    EXPECT_LE(rounds.started - rounds.taken, 1u);
}

// The reading sent is the round that was converted, in order: rounds of
// ADC 300, 301, 302, ... give means (rounded half up) of 300, 301, 302, ...
TEST_F(AdcRoundsTest, EachReadingComesFromItsOwnRound)
{
    run(0, 200);
    ASSERT_EQ(bus.readings.size(), 5u);
    for (size_t k = 0; k < bus.readings.size(); ++k) {
        ronny_message message{};
        ASSERT_TRUE(ronny_unpack(RONNY_DIALECT_STANDARD, bus.readings[k].data(), bus.readings[k].size(),
                                 &message));
        EXPECT_EQ(message.u.distances_mm[0], ir_distance_mm(IR_MODEL_SHORT, uint16_t(300 + k))) << k;
    }
}

// An ADC that says "finished" with no round started is not taken.
TEST_F(AdcRoundsTest, NothingIsTakenWithoutARoundInFlight)
{
    adc.result_waiting = true;
    unit.next_sample_ms = 1000; // nothing due
    EXPECT_EQ(adc_rounds_pass(&rounds, &unit, 10), 0);
    EXPECT_TRUE(bus.readings.empty());
    EXPECT_EQ(adc.starts, 0);
}

} // namespace
