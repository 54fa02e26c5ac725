/* Header bit fields XXYYZZZZ and module names. */
#include "protocol/ronny_protocol.h"

uint8_t ronny_header_make(ronny_module sender, ronny_module receiver, unsigned type)
{
    return RONNY_HEADER((unsigned)sender, (unsigned)receiver, type);
}

ronny_module ronny_header_sender(uint8_t header)
{
    return (ronny_module)RONNY_HEADER_SENDER(header);
}

ronny_module ronny_header_receiver(uint8_t header)
{
    return (ronny_module)RONNY_HEADER_RECEIVER(header);
}

unsigned ronny_header_type(uint8_t header)
{
    return RONNY_HEADER_TYPE(header);
}

const char *ronny_module_name(unsigned module)
{
    switch (module) {
    case RONNY_MODULE_CONTROL:
        return "control";
    case RONNY_MODULE_SENSOR:
        return "sensor";
    case RONNY_MODULE_COMM:
        return "comm";
    case RONNY_MODULE_PC:
        return "pc";
    default:
        return "?";
    }
}
