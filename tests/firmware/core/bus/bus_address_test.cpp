#include <gtest/gtest.h>

#include "core/bus/bus_address.h"

namespace {

// The addresses of 2015 system section 2.4.
TEST(BusAddress, UnitsHaveThe2015Addresses)
{
    EXPECT_EQ(bus_address_of_module(RONNY_MODULE_CONTROL), 0x09);
    EXPECT_EQ(bus_address_of_module(RONNY_MODULE_SENSOR), 0x0A);
    EXPECT_EQ(bus_address_of_module(RONNY_MODULE_COMM), 0x0B);
    EXPECT_EQ(BUS_ADDRESS_GENERAL_CALL, 0x00);
}

TEST(BusAddress, ThePcIsReachedThroughTheCommUnit)
{
    EXPECT_EQ(bus_address_of_module(RONNY_MODULE_PC), BUS_ADDRESS_COMM);
}

TEST(BusAddress, NoModuleHasNoAddress)
{
    EXPECT_EQ(bus_address_of_module(static_cast<ronny_module>(7)), BUS_ADDRESS_NONE);
}

TEST(BusAddress, BroadcastMessagesGoByGeneralCall)
{
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_SENSOR_READINGS), BUS_ADDRESS_GENERAL_CALL);
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_ODOMETRY), BUS_ADDRESS_GENERAL_CALL);
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_TAPE_FOUND), BUS_ADDRESS_GENERAL_CALL);
}

TEST(BusAddress, MessagesForThePcGoToTheCommUnit)
{
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_POSITION), BUS_ADDRESS_COMM);
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_MAPPED_GOAL), BUS_ADDRESS_COMM);
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_TAPE_REFERENCE), BUS_ADDRESS_COMM);
}

TEST(BusAddress, PcCommandsGoToTheirReceiver)
{
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_DRIVE_FORWARD), BUS_ADDRESS_CONTROL);
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_SET_KP), BUS_ADDRESS_CONTROL);
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_SET_MOTOR_TRIM), BUS_ADDRESS_CONTROL);
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_CALIBRATE_TAPE_SENSOR), BUS_ADDRESS_SENSOR);
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_REQUEST_REGULATOR_SETTINGS), BUS_ADDRESS_CONTROL);
}

// 0xD1's bits name the sensor unit, but the sound is the comm unit's.
TEST(BusAddress, TheSoundCommandGoesToTheCommUnit)
{
    EXPECT_EQ(bus_address_for_header(RONNY_HDR_PLAY_SOUND), BUS_ADDRESS_COMM);
}

// Every header of the table: broadcast -> general call, else the unit of
// the receiver on its route; every other byte value has no address.
TEST(BusAddress, EveryHeaderFollowsTheTable)
{
    for (unsigned header = 0; header < 256; header++) {
        const ronny_msg_id id = ronny_lookup(RONNY_DIALECT_STANDARD, static_cast<uint8_t>(header));
        const ronny_message_info *info = ronny_info(id);
        uint8_t address = bus_address_for_header(static_cast<uint8_t>(header));
        ronny_module sender = RONNY_MODULE_PC, receiver = RONNY_MODULE_PC;
        if (info == nullptr) {
            EXPECT_EQ(address, BUS_ADDRESS_NONE) << header;
        } else if (info->cast == RONNY_CAST_BROADCAST) {
            EXPECT_EQ(address, BUS_ADDRESS_GENERAL_CALL) << header;
        } else {
            ASSERT_TRUE(ronny_route(id, &sender, &receiver));
            EXPECT_EQ(address, bus_address_of_module(receiver)) << header;
        }
    }
}

TEST(BusAddress, AddressesMapBackToUnits)
{
    ronny_module module = RONNY_MODULE_PC;
    ASSERT_TRUE(bus_module_of_address(0x0A, &module));
    EXPECT_EQ(module, RONNY_MODULE_SENSOR);
    EXPECT_FALSE(bus_module_of_address(BUS_ADDRESS_GENERAL_CALL, &module));
    EXPECT_FALSE(bus_module_of_address(0x50, &module));
    EXPECT_EQ(module, RONNY_MODULE_SENSOR);
}

} // namespace
