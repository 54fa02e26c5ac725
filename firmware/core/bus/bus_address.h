/*
 * The I2C addresses of the three units (2015 system section 2.4) and which
 * address a protocol message goes to, derived from the message table.
 */
#ifndef RONNY_BUS_ADDRESS_H
#define RONNY_BUS_ADDRESS_H

#include <stdint.h>

#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 7-bit addresses. On the wire (SLA+W, TWAR) they are shifted left by one. */
#define BUS_ADDRESS_GENERAL_CALL 0x00u /* every unit that enables general call */
#define BUS_ADDRESS_CONTROL 0x09u      /* 0001 001 */
#define BUS_ADDRESS_SENSOR 0x0Au       /* 0001 010 */
#define BUS_ADDRESS_COMM 0x0Bu         /* 0001 011 */

/* Returned when a header or module has no bus address. */
#define BUS_ADDRESS_NONE 0xFFu

/*
 * The address of the unit that receives messages for a module: control,
 * sensor and comm have their own; the PC is reached through the comm unit.
 * BUS_ADDRESS_NONE for a value that is no module.
 */
uint8_t bus_address_of_module(ronny_module module);

/*
 * Where a frame with this header is sent on the bus (standard dialect):
 * general call for a BROADCAST message, else the address of the module that
 * receives it (ronny_route, so 0xD1 goes to the comm unit although its bits
 * name the sensor unit). BUS_ADDRESS_NONE for an unknown header.
 */
uint8_t bus_address_for_header(uint8_t header);

/* The unit (module) that owns a 7-bit address; RONNY_MODULE_PC is never
 * returned. Returns 0 and leaves *module alone for any other address. */
int bus_module_of_address(uint8_t address, ronny_module *module);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_BUS_ADDRESS_H */
