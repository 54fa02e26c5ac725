#include "tests/station/x_server.hpp"

#include <QDir>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace ronny::test {

namespace {
// Runs `argv` in a child with its output silenced; -1 if fork fails.
pid_t spawn(const std::vector<std::string> &argv, int keepFd = -1)
{
    const pid_t pid = fork();
    if (pid != 0) {
        return pid;
    }
    const int null = open("/dev/null", O_RDWR);
    dup2(null, STDIN_FILENO);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    for (int fd = 3; fd < 1024; ++fd) {
        if (fd != keepFd) {
            close(fd);
        }
    }
    std::vector<char *> args;
    for (const std::string &arg : argv) {
        args.push_back(const_cast<char *>(arg.c_str()));
    }
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
}

void stop(pid_t pid)
{
    if (pid > 0) {
        kill(pid, SIGTERM);
        waitpid(pid, nullptr, 0);
    }
}
} // namespace

XServer::XServer(QSize screen)
{
    int fds[2];
    if (pipe(fds) != 0) {
        error_ = QStringLiteral("pipe: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
        return;
    }
    // -displayfd: the server picks a free display and writes its number.
    server_ = spawn({"Xvfb", "-displayfd", std::to_string(fds[1]), "-screen", "0",
                     std::to_string(screen.width()) + "x" + std::to_string(screen.height()) + "x24", "-nolisten",
                     "tcp"},
                    fds[1]);
    close(fds[1]);
    std::string number;
    pollfd ready{fds[0], POLLIN, 0};
    char byte = 0;
    // Generous: a loaded machine may take seconds to start a server.
    while (poll(&ready, 1, 30000) > 0 && read(fds[0], &byte, 1) == 1 && byte != '\n') {
        number += byte;
    }
    close(fds[0]);
    if (server_ < 0 || number.empty()) {
        error_ = QStringLiteral("Xvfb did not start (is the xvfb package installed?)");
        stop(server_);
        server_ = -1;
        return;
    }
    display_ = QStringLiteral(":%1").arg(QString::fromStdString(number));
    setenv("DISPLAY", display_.toLocal8Bit().constData(), 1);
    // openbox runs its --startup command once it manages the screen: the
    // tests begin only then (a window mapped before would stay unmanaged).
    const std::string readyFile = QDir::tempPath().toStdString() + "/ronny-x-ready-" + std::to_string(getpid()) + "-" + number;
    unlink(readyFile.c_str());
    windowManager_ = spawn({"openbox", "--startup", "touch " + readyFile});
    for (int waited = 0; access(readyFile.c_str(), F_OK) != 0 && waited < 600; ++waited) {
        usleep(50 * 1000); // up to 30 s on a loaded machine
    }
    if (access(readyFile.c_str(), F_OK) != 0) {
        error_ = QStringLiteral("openbox did not start (is the openbox package installed?)");
        display_.clear();
        return;
    }
    unlink(readyFile.c_str());
}

XServer::~XServer()
{
    stop(windowManager_);
    stop(server_);
}

} // namespace ronny::test
