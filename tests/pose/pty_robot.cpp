#include "tests/pose/pty_robot.hpp"

#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include "recording/writer.hpp"

namespace ronny::pose::test {

namespace {

std::vector<std::string> withTruth(std::vector<std::string> command, const std::string &truthPath)
{
    std::remove(truthPath.c_str());
    command.push_back("--truth");
    command.push_back(truthPath);
    return command;
}

// How long the robot's clock may stand still on a busy machine before the
// program is taken to have stalled.
constexpr double kStalledAfterS = 30.0;

} // namespace

PtyRobot::PtyRobot(std::vector<std::string> command, const std::string &truthPath)
    : truthPath_(truthPath), process_(withTruth(std::move(command), truthPath)),
      begin_(std::chrono::steady_clock::now())
{
    const std::string pty = process_.readLine(std::chrono::seconds(30));
    if (pty.empty())
        return;
    fd_ = ::open(pty.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    termios raw{};
    if (fd_ >= 0 && ::tcgetattr(fd_, &raw) == 0) {
        ::cfmakeraw(&raw);
        ::tcsetattr(fd_, TCSANOW, &raw);
    }
    truthFile_ = std::fopen(truthPath_.c_str(), "r");
    if (!truthFile_) {
        ::close(fd_);
        fd_ = -1;
        return;
    }
    // The program writes its first truth line once the port is open.
    const double giveUp = wallS() + kStalledAfterS;
    while (latest_.simS == 0.0 && wallS() < giveUp)
        takeIn();
}

PtyRobot::~PtyRobot()
{
    if (fd_ >= 0)
        ::close(fd_);
    if (truthFile_)
        std::fclose(truthFile_);
}

double PtyRobot::wallS() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
}

void PtyRobot::send(uint8_t header)
{
    if (::write(fd_, &header, 1) == 1)
        sent_.push_back({wallS(), {header}});
}

void PtyRobot::takeIn()
{
    pollfd entry{fd_, POLLIN, 0};
    ::poll(&entry, 1, 2);
    uint8_t buffer[1024];
    ssize_t got;
    while ((got = ::read(fd_, buffer, sizeof buffer)) > 0)
        chunks_.push_back({wallS(), std::vector<uint8_t>(buffer, buffer + got)});
    // The truth file's new lines: the last whole one is where the robot is.
    char text[4096];
    std::size_t read;
    while ((read = std::fread(text, 1, sizeof text, truthFile_)) > 0)
        partialLine_.append(text, read);
    std::clearerr(truthFile_); // the file grows: read on next time
    const std::size_t end = partialLine_.rfind('\n');
    if (end == std::string::npos)
        return;
    const std::size_t start = partialLine_.rfind('\n', end - 1);
    const std::string last = partialLine_.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1));
    partialLine_.erase(0, end + 1);
    if (last.rfind("sim_s", 0) != 0) {
        const std::vector<TruthSample> parsed =
            parseTruthCsv("sim_s,pc_bytes,x_mm,y_mm,heading_deg,collisions\n" + last + "\n");
        if (!parsed.empty())
            latest_ = parsed.front();
    }
}

void PtyRobot::pass(double seconds)
{
    const double until = nowS() + seconds;
    double lastProgress = wallS();
    double lastClock = nowS();
    while (nowS() < until) {
        takeIn();
        if (nowS() != lastClock) {
            lastClock = nowS();
            lastProgress = wallS();
        } else if (wallS() - lastProgress > kStalledAfterS) {
            throw std::runtime_error("the robot's clock stood still for 30 s");
        }
    }
}

int PtyRobot::stop() { return process_.stop(); }

std::vector<TruthSample> PtyRobot::truthSamples() const
{
    return parseTruthCsv(ronny::test::readFile(truthPath_));
}

void PtyRobot::writeRecording(const std::string &path) const
{
    recording::SessionHeader header;
    header.link = "serial";
    header.linkSettings = {{"port", "pty"}, {"baud", "115200"}};
    recording::Writer writer(path, header, recording::Writer::Mode::Replace);
    // Both directions in the order of their times.
    std::size_t sent = 0;
    for (const Chunk &chunk : chunks_) {
        for (; sent < sent_.size() && sent_[sent].timeS <= chunk.timeS; ++sent)
            writer.appendAt(recording::Direction::Sent, static_cast<uint64_t>(sent_[sent].timeS * 1e6),
                            sent_[sent].bytes.data(), sent_[sent].bytes.size());
        writer.appendAt(recording::Direction::Received, static_cast<uint64_t>(chunk.timeS * 1e6), chunk.bytes.data(),
                        chunk.bytes.size());
    }
    writer.close();
    if (!writer.error().empty())
        throw std::runtime_error("cannot write " + path + ": " + writer.error());
}

} // namespace ronny::pose::test
