// Between plain decoded events and the timed events links deliver.
#ifndef RONNY_TESTS_SUPPORT_TIMED_EVENTS_HPP
#define RONNY_TESTS_SUPPORT_TIMED_EVENTS_HPP

#include <QByteArray>
#include <cstdint>
#include <vector>

#include "link/decoded_batch.hpp"
#include "protocol/ronny_message.hpp"
#include "recording/timed_event.hpp"

namespace ronny::test {

// Decoded events as the robot's, all at one session time: what a link hands
// the models.
std::vector<recording::TimedEvent> received(std::vector<ronny::Event> events, uint64_t timeUs = 0);
// Appends the events of one direction of a batch, without their times.
void appendEvents(const link::DecodedBatch &batch, recording::Direction direction, std::vector<ronny::Event> &out);
// The events of some bytes (a whole stream: an incomplete frame at the end
// is not reported).
std::vector<ronny::Event> decodedEvents(const QByteArray &bytes, ronny_dialect dialect = RONNY_DIALECT_STANDARD);
// The protocol log's rows of what the station asks a robot when a link
// opens (session::robotStateRequestFrames: the settings, the phase).
int openingRequestRows();

} // namespace ronny::test

#endif
