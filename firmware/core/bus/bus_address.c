#include "core/bus/bus_address.h"

uint8_t bus_address_of_module(ronny_module module)
{
    switch (module) {
    case RONNY_MODULE_CONTROL:
        return BUS_ADDRESS_CONTROL;
    case RONNY_MODULE_SENSOR:
        return BUS_ADDRESS_SENSOR;
    case RONNY_MODULE_COMM:
        return BUS_ADDRESS_COMM;
    case RONNY_MODULE_PC:
        /* The PC is not on the bus; the comm unit forwards to it. */
        return BUS_ADDRESS_COMM;
    }
    return BUS_ADDRESS_NONE;
}

uint8_t bus_address_for_header(uint8_t header)
{
    ronny_msg_id id = ronny_lookup(RONNY_DIALECT_STANDARD, header);
    const ronny_message_info *info = ronny_info(id);
    ronny_module sender;
    ronny_module receiver;
    if (info == 0 || !ronny_route(id, &sender, &receiver)) {
        return BUS_ADDRESS_NONE;
    }
    if (info->cast == RONNY_CAST_BROADCAST) {
        return BUS_ADDRESS_GENERAL_CALL;
    }
    return bus_address_of_module(receiver);
}

int bus_module_of_address(uint8_t address, ronny_module *module)
{
    switch (address) {
    case BUS_ADDRESS_CONTROL:
        *module = RONNY_MODULE_CONTROL;
        return 1;
    case BUS_ADDRESS_SENSOR:
        *module = RONNY_MODULE_SENSOR;
        return 1;
    case BUS_ADDRESS_COMM:
        *module = RONNY_MODULE_COMM;
        return 1;
    default:
        return 0;
    }
}
