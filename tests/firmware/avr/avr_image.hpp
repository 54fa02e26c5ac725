// An AVR image (.elf) as avr-objdump shows it: its call graph and where its
// RAM ends.
#ifndef RONNY_TEST_FIRMWARE_AVR_AVR_IMAGE_HPP
#define RONNY_TEST_FIRMWARE_AVR_AVR_IMAGE_HPP

#include <cstdint>
#include <string>

#include "tests/firmware/avr/call_graph.hpp"

namespace ronny::firmware::test {

struct AvrImage {
    CallGraph graph;
    uint32_t staticRamBytes = 0; // .data + .bss, from the start of RAM
};

// Runs avr-objdump on `elf`; throws with its output when that fails.
AvrImage readAvrImage(const std::string &objdump, const std::string &elf);

} // namespace ronny::firmware::test

#endif
