// What the session list's tests do to the list as a user or the station
// would: change its folder and wait for the new listing, click a row.
#ifndef RONNY_TESTS_WIDGETS_SESSION_LIST_STEPS_HPP
#define RONNY_TESTS_WIDGETS_SESSION_LIST_STEPS_HPP

#include <functional>

#include "widgets/session_list.hpp"

namespace ronny::test {

// Runs `change` and waits until the list has listed its folder again;
// false when no new listing came.
bool refreshOf(widgets::SessionList &list, const std::function<void()> &change);

// A click on the row's start time, as a user picks a session.
void clickRow(widgets::SessionList &list, int row);

} // namespace ronny::test

#endif
