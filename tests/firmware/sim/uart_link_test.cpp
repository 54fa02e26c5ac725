#include <gtest/gtest.h>

#include "sim/uart_link.hpp"

using namespace ronny::sim;

namespace {

SimTime runIdle(UartLink &uart, std::vector<uint8_t> &toRobot, SimTime now = 0)
{
    for (int guard = 0; guard < 100000; ++guard) {
        const SimTime next = uart.nextEvent(now);
        if (next == kNever)
            return now;
        now = next;
        uart.advance(now, toRobot);
    }
    ADD_FAILURE() << "uart never got idle";
    return now;
}

} // namespace

TEST(UartLink, EachByteTakesTenBitTimesAt115200Baud)
{
    EXPECT_NEAR(static_cast<double>(kUartByteTime), 1e10 / 115200.0, 1.0);
    UartLink uart;
    const uint8_t frame[] = {0x30, 16, 16};
    ASSERT_TRUE(uart.robotWrite(frame, 3));
    std::vector<uint8_t> toRobot;
    const SimTime end = runIdle(uart, toRobot);
    EXPECT_EQ(end, 3 * kUartByteTime);
    EXPECT_EQ(uart.pcRead(), std::vector<uint8_t>(frame, frame + 3));
    EXPECT_TRUE(toRobot.empty());
}

TEST(UartLink, BytesArriveOneAtATime)
{
    UartLink uart;
    const uint8_t frame[] = {1, 2, 3, 4};
    uart.robotWrite(frame, 4);
    std::vector<uint8_t> toRobot;
    uart.advance(0, toRobot);
    uart.advance(2 * kUartByteTime, toRobot);
    EXPECT_EQ(uart.pcRead(), (std::vector<uint8_t>{1, 2}));
}

TEST(UartLink, PcBytesReachTheRobotAtLineSpeed)
{
    UartLink uart;
    const uint8_t bytes[] = {0xC1, 0xC1, 0xC1, 0xC1, 0xC1};
    uart.pcWrite(bytes, 5);
    std::vector<uint8_t> toRobot;
    const SimTime end = runIdle(uart, toRobot);
    EXPECT_EQ(end, 5 * kUartByteTime);
    EXPECT_EQ(toRobot.size(), 5u);
}

TEST(UartLink, AFullTransmitRingRefusesWholeFrames)
{
    UartLink uart;
    uint8_t frame[11] = {0xB0};
    int taken = 0;
    while (uart.robotWrite(frame, 11))
        ++taken;
    EXPECT_EQ(taken, (kUartTxRingSize - 1) / 11);
    EXPECT_EQ(uart.txOverflows(), 1u);
}
