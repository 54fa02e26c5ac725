// Everything the station's models show, as one text: two sessions showed the
// same state exactly when their snapshots are equal (and a failing comparison
// prints what differs).
#ifndef RONNY_TESTS_SUPPORT_MODEL_SNAPSHOT_HPP
#define RONNY_TESTS_SUPPORT_MODEL_SNAPSHOT_HPP

#include <string>
#include <vector>

#include "model/station_models.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::test {

std::string snapshotOf(const model::StationModels &models);

// The JSON lines of decoded events (as `ronny decode` prints them).
std::vector<std::string> jsonLinesOf(const std::vector<ronny::Event> &events);

} // namespace ronny::test

#endif
