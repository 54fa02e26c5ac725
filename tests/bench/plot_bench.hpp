// Sensor plot speed figure: redraws with a 30-minute session in the history.
#ifndef RONNY_TESTS_STATION_BENCH_PLOT_BENCH_HPP
#define RONNY_TESTS_STATION_BENCH_PLOT_BENCH_HPP

namespace ronny::test {

void benchSensorPlot(int frames);

} // namespace ronny::test

#endif
