// The robot's port under a stable name (like /dev/rfcomm0), pointing at
// whichever pseudo-terminal currently plays the robot: a test yanks the link
// by removing the name and closing the peer, and brings it back under the
// same name.
#ifndef RONNY_TESTS_SUPPORT_STABLE_PORT_NAME_HPP
#define RONNY_TESTS_SUPPORT_STABLE_PORT_NAME_HPP

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace ronny::test {

class StablePortName {
public:
    QString path() const { return dir_.filePath(QStringLiteral("robot")); }
    void pointAt(const QString &target)
    {
        QFile::remove(path());
        ASSERT_TRUE(QFile::link(target, path()));
    }
    void remove() { QFile::remove(path()); }

private:
    QTemporaryDir dir_;
};

} // namespace ronny::test

#endif
