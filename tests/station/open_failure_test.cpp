// What cannot be opened (a maze, a recording, a port) is said in the window,
// in the banner above the map, and the window stays usable: the next open
// that works hides the banner.
#include <QFile>
#include <QLineEdit>
#include <cstdio>
#include <unistd.h>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "station/main_window.hpp"
#include "station/open_failure_echo.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;

namespace {
class OpenFailure : public ::testing::Test {
protected:
    void SetUp() override
    {
        window = std::make_unique<MainWindow>(settings.settings());
        window->resize(1280, 720);
        window->show();
        spin(50);
    }
    QString bannerText() const { return window->openFailureBanner()->text(); }
    // The object names of the banners shown, for a failure's message.
    std::string shownBanners() const
    {
        std::string names;
        for (QWidget *banner : window->banner()->findChildren<QWidget *>(QString(), Qt::FindDirectChildrenOnly))
            if (banner->isVisible())
                names += banner->objectName().toStdString() + " ";
        return names;
    }
    // Writes `text` as a file in the temporary folder; its path.
    QString file(const char *name, const QByteArray &text)
    {
        const QString path = dir.filePath(QLatin1String(name));
        QFile out(path);
        EXPECT_TRUE(out.open(QIODevice::WriteOnly));
        out.write(text);
        return path;
    }
    bool bannerShown() const { return window->openFailureBanner()->isVisible() && window->banner()->isVisible(); }
    TemporarySettings settings;
    QTemporaryDir dir;
    std::unique_ptr<MainWindow> window;
};

int lineCount(const QString &text) { return static_cast<int>(text.count(QLatin1Char('\n'))) + 1; }
} // namespace

TEST_F(OpenFailure, ABadMazeIsSaidInTheWindow)
{
    EXPECT_FALSE(window->banner()->isVisible());
    EXPECT_FALSE(window->session().openSimulation(dir.filePath(QStringLiteral("no-such.maze"))));
    EXPECT_TRUE(bannerShown());
    EXPECT_TRUE(bannerText().contains(QStringLiteral("simulated robot"))) << bannerText().toStdString();
    EXPECT_TRUE(bannerText().contains(QStringLiteral("no-such.maze"))) << bannerText().toStdString();
}

TEST_F(OpenFailure, AFileThatIsNoRecordingIsSaidAndThenAWorkingOpenHidesIt)
{
    ASSERT_FALSE(window->session().openReplay(QStringLiteral(RONNY_TEST_MAZE_DIR "/01-straight.txt")));
    EXPECT_TRUE(bannerShown());
    EXPECT_TRUE(bannerText().contains(QStringLiteral("recording"))) << bannerText().toStdString();
    ASSERT_TRUE(openScannedReplay(window->session(), QStringLiteral(RONNY_TEST_SAMPLE_RECORDING)));
    EXPECT_TRUE(waitUntil([this] { return !window->openFailureBanner()->isVisible(); }));
    EXPECT_FALSE(window->banner()->isVisible());
}

TEST_F(OpenFailure, APortThatCannotOpenIsSaidAndDismissable)
{
    window->session().openSerial(dir.filePath(QStringLiteral("ttyNothing")), 115200);
    ASSERT_TRUE(waitUntil([this] { return bannerShown(); }));
    EXPECT_TRUE(bannerText().contains(QStringLiteral("ttyNothing"))) << bannerText().toStdString();
    QTest::mouseClick(window->openFailureBanner()->dismissButton(), Qt::LeftButton);
    EXPECT_FALSE(window->openFailureBanner()->isVisible());
    EXPECT_FALSE(window->banner()->isVisible()) << shownBanners(); // it takes no room once empty
}

TEST_F(OpenFailure, AnErrorOfAnyLengthTakesTwoLinesInTheBannerOneInTheStatusLinesAndTheRestInDetails)
{
    QByteArray typos; // 50 problems: 20 listed, the rest counted, 21 lines
    for (int row = 0; row < 50; ++row)
        typos += "#x########\n";
    const int mapTop = window->mapPanel()->mapTo(window.get(), QPoint()).y();
    EXPECT_FALSE(window->session().openSimulation(file("typos.txt", typos)));
    spin(50);
    ASSERT_TRUE(bannerShown());
    const int lineHeight = window->openFailureBanner()->fontMetrics().lineSpacing();
    EXPECT_LE(lineCount(window->openFailureBanner()->shownText()), 2);
    EXPECT_LE(window->openFailureBanner()->height(), 2 * lineHeight + 20);
    EXPECT_LE(window->banner()->height(), 2 * lineHeight + 20);
    // The map gives way by the banner's two lines at most.
    EXPECT_LE(window->mapPanel()->mapTo(window.get(), QPoint()).y() - mapTop, 2 * lineHeight + 24);
    // What failed and what to do are in the two lines.
    EXPECT_TRUE(window->openFailureBanner()->shownText().startsWith(QStringLiteral("Could not start the simulated robot: ")))
        << window->openFailureBanner()->shownText().toStdString();
    // The connection bar's status and the window's status line: one line.
    EXPECT_EQ(lineCount(window->connectionBar()->statusLabel()->text()), 1);
    EXPECT_LE(window->connectionBar()->statusLabel()->height(), lineHeight + 8);
    EXPECT_EQ(lineCount(window->statusBar()->currentMessage()), 1);
    EXPECT_LE(window->statusBar()->height(), 3 * lineHeight);

    // Details shows every line.
    ASSERT_TRUE(window->openFailureBanner()->detailsButton()->isVisible());
    QTest::mouseClick(window->openFailureBanner()->detailsButton(), Qt::LeftButton);
    QMessageBox *details = window->openFailureBanner()->detailsWindow();
    ASSERT_NE(details, nullptr);
    EXPECT_TRUE(details->isVisible());
    EXPECT_TRUE(details->detailedText().contains(QStringLiteral("typos.txt:20:2: unknown character 'x'")))
        << details->detailedText().toStdString();
    EXPECT_TRUE(details->detailedText().contains(QStringLiteral("30 more problems not shown")));
    details->close();
}

TEST_F(OpenFailure, ATextFileAsMazeIsOneClearError)
{
    EXPECT_FALSE(window->session().openSimulation(file("bad-maze.txt", "This is no maze.\nIt is a letter.\n")));
    spin(50);
    ASSERT_TRUE(bannerShown());
    EXPECT_TRUE(bannerText().contains(QStringLiteral("bad-maze.txt:1:1: not a maze file")))
        << bannerText().toStdString();
    EXPECT_EQ(lineCount(bannerText()), 1) << bannerText().toStdString();
}

TEST_F(OpenFailure, EachPartOfTheMessageEndsWithAFullStop)
{
    EXPECT_FALSE(window->session().openSimulation(dir.filePath(QStringLiteral("no-such.maze"))));
    EXPECT_TRUE(bannerText().contains(QStringLiteral("No such file or directory. Choose another port")))
        << bannerText().toStdString();
    window->session().openSerial(dir.filePath(QStringLiteral("ttyNothing")), 115200);
    ASSERT_TRUE(waitUntil([this] { return bannerText().contains(QStringLiteral("ttyNothing")); }));
    EXPECT_TRUE(bannerText().contains(QStringLiteral(". Choose another port"))) << bannerText().toStdString();
    EXPECT_FALSE(bannerText().contains(QStringLiteral(".. "))) << bannerText().toStdString();
}

TEST_F(OpenFailure, APortTypedInTheWindowThatCannotOpenIsSaidOnStderr)
{
    echoOpenFailuresOnStderr(window->session());
    const QString captured = dir.filePath(QStringLiteral("stderr.txt"));
    std::fflush(stderr);
    const int savedStderr = ::dup(STDERR_FILENO);
    std::FILE *capture = std::fopen(captured.toLocal8Bit().constData(), "w");
    ASSERT_NE(capture, nullptr);
    ::dup2(::fileno(capture), STDERR_FILENO);
    // As a user does: the path typed into the Robot field, then Open.
    const QString port = dir.filePath(QStringLiteral("rfcomm7"));
    window->connectionBar()->portBox()->lineEdit()->setText(port);
    QTest::mouseClick(window->connectionBar()->openButton(), Qt::LeftButton);
    const bool failed = waitUntil([this] { return bannerShown(); });
    std::fflush(stderr);
    ::dup2(savedStderr, STDERR_FILENO);
    ::close(savedStderr);
    std::fclose(capture);
    ASSERT_TRUE(failed);
    QFile written(captured);
    ASSERT_TRUE(written.open(QIODevice::ReadOnly));
    const QString said = QString::fromLocal8Bit(written.readAll());
    EXPECT_TRUE(said.contains(QStringLiteral("ronny-station: Could not open ") + port)) << said.toStdString();
}
