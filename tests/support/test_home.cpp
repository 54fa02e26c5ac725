#include "tests/support/test_home.hpp"

#include <QDir>
#include <QFile>
#include <QStandardPaths>

namespace ronny::test {

TestHome::TestHome() : oldHome_(qgetenv("HOME")), oldDataHome_(qgetenv("XDG_DATA_HOME"))
{
    hadDataHome_ = qEnvironmentVariableIsSet("XDG_DATA_HOME");
    qputenv("HOME", dir_.path().toLocal8Bit());
    qputenv("XDG_DATA_HOME", QDir(dir_.path()).filePath(QStringLiteral(".local/share")).toLocal8Bit());
}

TestHome::~TestHome()
{
    qputenv("HOME", oldHome_);
    if (hadDataHome_) {
        qputenv("XDG_DATA_HOME", oldDataHome_);
    } else {
        qunsetenv("XDG_DATA_HOME");
    }
}

QString TestHome::folder(const QString &relative) const
{
    const QString path = QDir(dir_.path()).filePath(relative);
    QDir().mkpath(path);
    return path;
}

QString TestHome::trash() const
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation)).filePath(QStringLiteral("Trash"));
}

void TestHome::blockTheTrash() const
{
    QDir().mkpath(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation));
    QFile blocker(trash());
    blocker.open(QIODevice::WriteOnly);
}

} // namespace ronny::test
