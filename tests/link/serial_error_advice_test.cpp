// Every serial error message that suggests a fix points at a section that
// exists in docs/connecting.md.
#include <gtest/gtest.h>

#include <QFile>
#include <QRegularExpression>
#include <QSet>

#include "link/serial_error_advice.hpp"

using namespace ronny::link;

namespace {

// GitHub-style anchors of the Markdown headings of a file.
QSet<QString> headingAnchors(const QString &path)
{
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
    QSet<QString> anchors;
    const QStringList lines = QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'));
    for (QString line : lines) {
        if (!line.startsWith(QLatin1Char('#')))
            continue;
        line.remove(QRegularExpression(QStringLiteral("^#+\\s*")));
        QString anchor = line.trimmed().toLower();
        anchor.remove(QRegularExpression(QStringLiteral("[^a-z0-9 \\-]")));
        anchor.replace(QLatin1Char(' '), QLatin1Char('-'));
        anchors.insert(anchor);
    }
    return anchors;
}

const QList<QSerialPort::SerialPortError> kErrorsWithAFix = {
    QSerialPort::PermissionError, QSerialPort::DeviceNotFoundError, QSerialPort::OpenError,
    QSerialPort::ResourceError};

} // namespace

TEST(SerialErrorAdvice, EveryFixPointsAtAnExistingSectionOfConnectingMd)
{
    const QSet<QString> anchors =
        headingAnchors(QStringLiteral(RONNY_DOCS_DIR) + QStringLiteral("/connecting.md"));
    ASSERT_FALSE(anchors.isEmpty());
    for (const auto error : kErrorsWithAFix) {
        const QString section = ronny::link::connectingSectionFor(error);
        EXPECT_TRUE(anchors.contains(section)) << section.toStdString();
        EXPECT_TRUE(ronny::link::adviceFor(error).contains(
            QStringLiteral("docs/connecting.md#") + section));
    }
}

TEST(SerialErrorAdvice, PermissionDeniedNamesTheDialoutGroup)
{
    EXPECT_TRUE(ronny::link::adviceFor(QSerialPort::PermissionError).contains(QStringLiteral("dialout")));
}

TEST(SerialErrorAdvice, ErrorsWithoutAFixGiveNoAdvice)
{
    EXPECT_TRUE(ronny::link::adviceFor(QSerialPort::NoError).isEmpty());
    EXPECT_TRUE(ronny::link::adviceFor(QSerialPort::TimeoutError).isEmpty());
}

TEST(SerialErrorCause, OpenFailuresNameTheCauseNotAStaleErrno)
{
    EXPECT_EQ(openFailureCause(QSerialPort::PermissionError, QStringLiteral("File exists")),
              QStringLiteral("permission denied"));
    EXPECT_EQ(openFailureCause(QSerialPort::DeviceNotFoundError, QStringLiteral("File exists")),
              QStringLiteral("the device does not exist"));
    EXPECT_EQ(openFailureCause(QSerialPort::OpenError, QString()), QStringLiteral("the port is busy"));
}

TEST(SerialErrorCause, ALossNamesTheVanishedDeviceOrTheFailure)
{
    const QString stale = QStringLiteral("Inappropriate ioctl for device");
    EXPECT_EQ(lossCause(QSerialPort::ResourceError, false, stale), QStringLiteral("the device disappeared"));
    EXPECT_FALSE(lossCause(QSerialPort::ResourceError, true, stale).contains(stale));
    EXPECT_TRUE(lossCause(QSerialPort::PermissionError, true, stale)
                    .contains(QStringLiteral("docs/connecting.md#serial-permissions-on-linux")));
}
