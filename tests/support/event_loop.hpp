// Waiting on the Qt event loop in tests, without a fixed sleep.
#ifndef RONNY_TESTS_SUPPORT_EVENT_LOOP_HPP
#define RONNY_TESTS_SUPPORT_EVENT_LOOP_HPP

#include <functional>

namespace ronny::test {

// Processes events until `done` holds or `timeoutMs` passes; returns done().
bool waitUntil(const std::function<bool()> &done, int timeoutMs = 3000);
// Processes events for `ms`.
void spin(int ms);

} // namespace ronny::test

#endif
