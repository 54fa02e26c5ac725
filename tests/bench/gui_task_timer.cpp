#include "tests/bench/gui_task_timer.hpp"

#include <QElapsedTimer>
#include <QEvent>
#include <QMetaEnum>
#include <QThread>
#include <algorithm>
#include <ctime>

namespace ronny::test {

namespace {
constexpr std::size_t kLongestKept = 3;

double threadCpuMs()
{
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) / 1e6;
}

std::string kindOf(const QObject *receiver, const QEvent *event)
{
    const char *type = QMetaEnum::fromType<QEvent::Type>().valueToKey(event->type());
    return std::string(receiver->metaObject()->className()) + " " +
           (type ? type : std::to_string(static_cast<int>(event->type())));
}
} // namespace

GuiTaskTimer::GuiTaskTimer(int &argc, char **argv) : QApplication(argc, argv) {}

bool GuiTaskTimer::notify(QObject *receiver, QEvent *event)
{
    // Only the outermost event is a task; the events it sends on (a repaint's
    // paint events to each widget) are part of it.
    if (!timing_ || depth_ > 0 || QThread::currentThread() != thread()) {
        return QApplication::notify(receiver, event);
    }
    std::string kind = kindOf(receiver, event); // the receiver may be gone after
    QElapsedTimer wall;
    wall.start();
    const double cpuBefore = threadCpuMs();
    ++depth_;
    const bool handled = QApplication::notify(receiver, event);
    --depth_;
    const double cpuMs = threadCpuMs() - cpuBefore;
    const double wallMs = static_cast<double>(wall.nsecsElapsed()) / 1e6;
    cpuMsByKind_[kind].push_back(cpuMs);
    if (longest_.size() < kLongestKept || cpuMs > longest_.back().cpuMs) {
        longest_.push_back({cpuMs, wallMs, std::move(kind)});
        std::sort(longest_.begin(), longest_.end(), [](const Task &a, const Task &b) { return a.cpuMs > b.cpuMs; });
        longest_.resize(std::min(longest_.size(), kLongestKept));
    }
    return handled;
}

void GuiTaskTimer::print(std::FILE *out) const
{
    for (const Task &task : longest_) {
        std::fprintf(out, "  long task: %.1f ms of CPU (%.1f ms wall), %s\n", task.cpuMs, task.wallMs,
                     task.kind.c_str());
    }
    std::fprintf(out, "  %-48s %7s %9s %7s %7s %7s\n", "task (GUI thread's CPU ms)", "count", "total", "median",
                 "p99", "longest");
    for (auto [kind, cpuMs] : cpuMsByKind_) {
        std::sort(cpuMs.begin(), cpuMs.end());
        double total = 0;
        for (const double ms : cpuMs) {
            total += ms;
        }
        if (total < 20) {
            continue; // the many small kinds (a resize, a layout) weigh nothing
        }
        std::fprintf(out, "  %-48s %7zu %9.0f %7.2f %7.2f %7.1f\n", kind.c_str(), cpuMs.size(), total,
                     cpuMs[cpuMs.size() / 2], cpuMs[cpuMs.size() * 99 / 100], cpuMs.back());
    }
}

} // namespace ronny::test
