#include "tests/bringup/simulated_transfer.hpp"

namespace ronny::bringup::testing {

namespace {

template <typename Sequence>
double runTransferOnSimulation(ronny::sim::Simulation &simulation, Sequence &sequence, double limitS)
{
    using ronny::sim::kMillisecond;
    const auto start = simulation.now();
    const auto limit = start + static_cast<ronny::sim::SimTime>(limitS * 1000) * kMillisecond;
    ronny::Decoder decoder;
    auto sentAt = start;
    while (!sequence.finished() && simulation.now() < limit) {
        if (const auto frame = sequence.nextFrame()) {
            simulation.pcWrite(*frame);
            sentAt = simulation.now();
        }
        simulation.step(5 * kMillisecond);
        for (const auto &event : decoder.feed(simulation.pcRead()))
            if (!event.isError)
                if (const auto readBack = readBackOf(event.message))
                    sequence.onReadBack(*readBack);
        if (simulation.now() - sentAt > kTransferTimeoutMs * kMillisecond) {
            sequence.onTimeout();
            sentAt = simulation.now();
        }
    }
    return static_cast<double>(simulation.now() - start) / (1000.0 * kMillisecond);
}

} // namespace

double runWriteOnSimulation(ronny::sim::Simulation &simulation, CalibrationWrite &write, double limitS)
{
    return runTransferOnSimulation(simulation, write, limitS);
}

double runReadOnSimulation(ronny::sim::Simulation &simulation, CalibrationRead &read, double limitS)
{
    return runTransferOnSimulation(simulation, read, limitS);
}

} // namespace ronny::bringup::testing
