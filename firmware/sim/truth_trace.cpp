#include "sim/truth_trace.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ronny::sim {

TruthTrace::TruthTrace(const std::string &path, const Maze &maze)
    : file_(std::fopen(path.c_str(), "w")), path_(path), frame_(maze)
{
    if (!file_)
        throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    // Line by line: a reader may follow the file while the robot drives.
    std::setvbuf(file_, nullptr, _IOLBF, 0);
    if (std::fputs("sim_s,pc_bytes,x_mm,y_mm,heading_deg,collisions\n", file_) < 0)
        error_ = std::strerror(errno);
}

TruthTrace::~TruthTrace() { std::fclose(file_); }

void TruthTrace::sample(SimTime now, const World &world, uint64_t pcBytes)
{
    if (now < next_ || !error_.empty())
        return;
    next_ = now + kInterval;
    const MapPose pose = frame_.toMapPose(world.pose());
    if (std::fprintf(file_, "%.4f,%llu,%.1f,%.1f,%.2f,%d\n", seconds(now), static_cast<unsigned long long>(pcBytes),
                     pose.xMm, pose.yMm, pose.headingDeg, world.collisions()) < 0)
        error_ = "cannot write " + path_ + ": " + std::strerror(errno);
}

} // namespace ronny::sim
