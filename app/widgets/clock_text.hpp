// A session's clock as the station writes it everywhere (the replay's clock,
// the session list, the event list, the mission strip and report):
// "1:23.4", minutes and the whole tenths of seconds gone by.
#ifndef RONNY_WIDGETS_CLOCK_TEXT_HPP
#define RONNY_WIDGETS_CLOCK_TEXT_HPP

#include <QString>
#include <cstdint>

namespace ronny::widgets {

QString clockText(uint64_t timeUs);

} // namespace ronny::widgets

#endif
