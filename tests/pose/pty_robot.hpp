// The robot behind a pseudo-terminal, as the ground station meets it:
// `ronny sim --pty` or `ronny emu --pty`, started with --truth so that its
// true pose can be followed as it drives (the file grows line by line). What
// arrives is kept with its arrival times, and can be written as a recording
// of a serial link for `ronny export --track`.
#ifndef RONNY_TESTS_POSE_PTY_ROBOT_HPP
#define RONNY_TESTS_POSE_PTY_ROBOT_HPP

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tests/support/manual_route.hpp"
#include "tests/support/pose_truth.hpp"
#include "tests/support/process_runner.hpp"

namespace ronny::pose::test {

class PtyRobot : public RouteRobot {
public:
    // `command`: the program and its arguments, up to but not including
    // "--truth FILE", which is added.
    PtyRobot(std::vector<std::string> command, const std::string &truthPath);
    ~PtyRobot() override;

    // Whether the program printed its terminal and the terminal opened.
    bool connected() const { return fd_ >= 0; }
    // The robot's clock: the simulated (or emulated) time of the latest
    // truth line, which may run behind the wall clock on a busy machine.
    double nowS() override { return latest_.simS; }
    void send(uint8_t header) override;
    void pass(double seconds) override;
    sim::MapPose truth() override { return latest_.pose; }

    // Stops the program (SIGTERM); its exit status.
    int stop();
    const std::vector<Chunk> &chunks() const { return chunks_; }
    std::vector<TruthSample> truthSamples() const;
    // Writes what crossed the terminal, both ways, as a recording of a
    // serial link.
    void writeRecording(const std::string &path) const;

private:
    void takeIn();
    double wallS() const;

    std::string truthPath_;
    ronny::test::BackgroundProcess process_;
    int fd_ = -1;
    std::FILE *truthFile_ = nullptr;
    std::string partialLine_;
    TruthSample latest_;
    std::chrono::steady_clock::time_point begin_;
    std::vector<Chunk> chunks_;
    std::vector<Chunk> sent_;
};

} // namespace ronny::pose::test

#endif
