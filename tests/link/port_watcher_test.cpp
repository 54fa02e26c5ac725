// The list of serial ports, read off the GUI thread and again when /dev changes.
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThread>
#include <gtest/gtest.h>

#include "link/port_watcher.hpp"

using namespace ronny::link;

TEST(PortWatcher, ReadsTheSystemListOffTheGuiThread)
{
    PortWatcher watcher(QString{});
    QSignalSpy read(&watcher, &PortWatcher::portsRead);
    ASSERT_TRUE(read.wait(3000));
    EXPECT_EQ(watcher.ports(), PortWatcher::listPorts());
}

TEST(PortWatcher, ANewDeviceNodeTriggersARead)
{
    QTemporaryDir devices;
    PortWatcher watcher(devices.path());
    QSignalSpy read(&watcher, &PortWatcher::portsRead);
    ASSERT_TRUE(read.wait(3000)); // the first read at start
    read.clear();
    QFile node(devices.filePath(QStringLiteral("rfcomm0")));
    ASSERT_TRUE(node.open(QIODevice::WriteOnly));
    node.close();
    // Well before the 10 s safety poll.
    EXPECT_TRUE(read.wait(2000));
}
