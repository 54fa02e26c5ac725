// GoogleTest main for the tests under a real X server: starts Xvfb with the
// screen size of the first argument ("1280x720") and openbox on it, then
// runs the tests on Qt's xcb platform; a second argument "sv" runs them with
// the station in Swedish. When the X server cannot start, every
// test is skipped with the reason (CI installs the packages, so it runs).
#include <QApplication>
#include <QStandardPaths>
#include <QStringList>
#include <cstdio>
#include <gtest/gtest.h>
#include <memory>

#include "station/station_language.hpp"
#include "tests/station/x_server.hpp"

namespace {
QString skipReason;
}

namespace ronny::test {
QString xSkipReason() { return skipReason; }
} // namespace ronny::test

int main(int argc, char **argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    QSize screen(1280, 720);
    if (argc > 1) {
        const QStringList parts = QString::fromLocal8Bit(argv[1]).split(QLatin1Char('x'));
        if (parts.size() == 2) {
            screen = QSize(parts[0].toInt(), parts[1].toInt());
        }
    }
    ronny::test::XServer server(screen);
    if (server.display().isEmpty()) {
        skipReason = QStringLiteral("no X server: %1").arg(server.error());
        qputenv("QT_QPA_PLATFORM", "offscreen"); // the tests still need an application
    } else {
        qputenv("QT_QPA_PLATFORM", "xcb");
    }
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    ronny::station::StationLanguage language;
    if (argc > 2 && QByteArray(argv[2]) == "sv") {
        language = ronny::station::useLanguage(ronny::station::localeOf(ronny::station::LanguageChoice::Swedish));
        if (language.note) {
            std::fputs(language.note->toLocal8Bit().constData(), stderr);
            return 1;
        }
    }
    return RUN_ALL_TESTS();
}
