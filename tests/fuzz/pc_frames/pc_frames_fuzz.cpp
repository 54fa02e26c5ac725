// libFuzzer target for the way the control unit gets the PC's frames: bytes
// from the PC, with pauses between them, go through the comm unit's frame
// reader; every frame it accepts goes to the control unit (in the mode the
// first byte chooses) as the bus delivers it, and the control unit's clock
// ticks on. Properties: every byte fed is in an accepted frame, dropped and
// counted, or in the frame still being read; an accepted frame is a whole,
// valid frame of a message the PC sends; whatever the control unit puts on
// the bus is a valid frame no longer than the bus carries; its motor outputs
// and claw pulse stay ones it can drive.
#include <cstdint>
#include <cstdlib>

extern "C" {
#include "core/comm/pc_frame_reader.h"
#include "core/control/control_claw.h"
#include "core/control/control_unit.h"
#include "protocol/ronny_protocol.h"
}

namespace {

void check(bool condition)
{
    if (!condition)
        std::abort();
}

struct ControlOutputs {
    uint8_t leftDirection = 0, rightDirection = 0;
};

int busSend(void *, uint8_t address, const uint8_t *frame, uint8_t length)
{
    ronny_message message;
    check(address < 0x80);
    check(length >= 1 && length <= BUS_FRAME_MAX);
    check(ronny_unpack(RONNY_DIALECT_STANDARD, frame, length, &message));
    return 1;
}

void setMotors(void *context, uint8_t, uint8_t leftDirection, uint8_t, uint8_t rightDirection)
{
    auto *outputs = static_cast<ControlOutputs *>(context);
    outputs->leftDirection = leftDirection;
    outputs->rightDirection = rightDirection;
}

// The frame the reader holds is one the PC may send, whole and valid.
void checkAccepted(const pc_frame_reader &reader)
{
    const ronny_msg_id id = ronny_lookup(RONNY_DIALECT_STANDARD, reader.frame[0]);
    const ronny_message_info *info = ronny_info(id);
    ronny_module sender;
    ronny_module receiver;
    check(info != nullptr && reader.length == info->length);
    check(ronny_route(id, &sender, &receiver) && sender == RONNY_MODULE_PC);
    ronny_message message;
    check(ronny_unpack(RONNY_DIALECT_STANDARD, reader.frame, reader.length, &message));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    if (size == 0)
        return 0;
    ControlOutputs outputs;
    control_io io{};
    io.bus_send = busSend;
    io.set_motors = setMotors;
    static control_unit unit; // large: not on the stack
    control_init(&unit, &io, &outputs);
    uint32_t now = 0;
    control_mode_switch(&unit, (data[0] & 1) ? CONTROL_MODE_MANUAL : CONTROL_MODE_AUTONOMOUS, now);
    if (data[0] & 2)
        control_start_button(&unit, now);

    pc_frame_reader reader;
    pc_frame_reader_init(&reader);
    uint64_t fed = 0, inFrames = 0;
    // Pairs of bytes: a pause (0..255 ms when its top bit is set, else none)
    // and a byte from the PC.
    for (std::size_t at = 1; at + 2 <= size; at += 2) {
        if (data[at] & 0x80) {
            now += data[at] & 0x7F ? (data[at] & 0x7Fu) * 2u : 1u;
            control_tick(&unit, now);
        }
        ++fed;
        if (pc_frame_reader_byte(&reader, data[at + 1], now)) {
            checkAccepted(reader);
            inFrames += reader.length;
            control_bus_frame(&unit, reader.frame, reader.length, now);
        }
        const uint16_t claw = control_claw_pulse(&unit);
        check(claw == CONTROL_CLAW_NO_PULSE || claw == CONTROL_CLAW_OPEN_PULSE_US ||
              claw == CONTROL_CLAW_CLOSED_PULSE_US);
        check(outputs.leftDirection <= 1 && outputs.rightDirection <= 1);
    }
    pc_frame_reader_expire(&reader, now + PC_FRAME_TIMEOUT_MS + 1);
    check(reader.expected == 0);
    check(fed == inFrames + reader.counters.bytes_dropped);
    check(reader.counters.frames * 1ull <= fed);
    return 0;
}
