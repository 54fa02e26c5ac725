// The GUI thread's single tasks under a load: every event it handles from
// its event loop (a batch of decoded events taken from the link thread, a
// repaint, a timer) timed in wall-clock time and in the thread's own CPU
// time. A long gap of the GUI thread is either one long task or a short one
// that other processes on the machine preempted; the CPU time tells which.
#ifndef RONNY_TESTS_BENCH_GUI_TASK_TIMER_HPP
#define RONNY_TESTS_BENCH_GUI_TASK_TIMER_HPP

#include <QApplication>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace ronny::test {

class GuiTaskTimer : public QApplication {
public:
    GuiTaskTimer(int &argc, char **argv);

    void setTiming(bool on) { timing_ = on; }
    // The longest tasks by CPU time and every kind of task (receiver and
    // event type) with its count and CPU time: total, median, p99, longest.
    void print(std::FILE *out) const;

    bool notify(QObject *receiver, QEvent *event) override;

private:
    struct Task {
        double cpuMs;
        double wallMs;
        std::string kind;
    };

    bool timing_ = false;
    int depth_ = 0;
    std::vector<Task> longest_; // the few longest, by CPU time
    std::map<std::string, std::vector<double>> cpuMsByKind_;
};

} // namespace ronny::test

#endif
