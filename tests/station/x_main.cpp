// GoogleTest main for the tests under a real X server: starts Xvfb with the
// screen size of the first argument ("1280x720") and openbox on it, then
// runs the tests on Qt's xcb platform, with the application font and
// palette of the station's options that follow (--font-scale 1.25
// --palette dark), read by the station's own command line; a second
// argument "sv" runs them with the station in Swedish (as View > Language
// chooses it). When the X server cannot start, every
// test is skipped with the reason (CI installs the packages, so it runs).
#include <QApplication>
#include <QStandardPaths>
#include <QStringList>
#include <cstdio>
#include <gtest/gtest.h>
#include <memory>

#include "station/appearance.hpp"
#include "station/command_line.hpp"
#include "station/station_language.hpp"
#include "tests/station/x_server.hpp"

namespace {
QString skipReason;
QString lookName;
}

namespace ronny::test {
QString xSkipReason() { return skipReason; }
QString xLookName() { return lookName; }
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
    int firstOption = 2;
    ronny::station::StationLanguage language;
    const bool swedish = argc > 2 && QByteArray(argv[2]) == "sv";
    if (swedish) {
        language = ronny::station::useLanguage(ronny::station::localeOf(ronny::station::LanguageChoice::Swedish));
        if (language.note) {
            std::fputs(language.note->toLocal8Bit().constData(), stderr);
            return 1;
        }
        ++firstOption;
    }
    QStringList options = {QStringLiteral("ronny-station")};
    for (int i = firstOption; i < argc; ++i) {
        options << QString::fromLocal8Bit(argv[i]);
    }
    const auto parsed = ronny::station::parseCommandLine(options);
    if (!parsed.run) {
        std::fputs(parsed.error.toLocal8Bit().constData(), stderr);
        return 2;
    }
    ronny::station::applyAppearance(parsed.options.appearance);
    // "1280x720", "1280x720-font125-dark", "sv-1024x600": the render's name.
    lookName = QStringLiteral("%1%2x%3").arg(swedish ? QStringLiteral("sv-") : QString()).arg(screen.width()).arg(screen.height());
    if (parsed.options.appearance.fontScale != 1.0) {
        lookName += QStringLiteral("-font%1").arg(qRound(parsed.options.appearance.fontScale * 100));
    }
    if (parsed.options.appearance.palette != ronny::station::PaletteChoice::Desktop) {
        lookName += parsed.options.appearance.palette == ronny::station::PaletteChoice::Dark ? QStringLiteral("-dark")
                                                                                             : QStringLiteral("-light");
    }
    return RUN_ALL_TESTS();
}
