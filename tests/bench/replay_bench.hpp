// Replay speed figures: loading a 30-minute session and seeking in it.
#ifndef RONNY_TESTS_STATION_BENCH_REPLAY_BENCH_HPP
#define RONNY_TESTS_STATION_BENCH_REPLAY_BENCH_HPP

namespace ronny::test {

void benchReplaySeek(int seeks);

} // namespace ronny::test

#endif
