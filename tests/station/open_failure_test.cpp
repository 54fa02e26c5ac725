// What cannot be opened (a maze, a recording, a port) is said in the window,
// in the banner above the map, and the window stays usable: the next open
// that works hides the banner.
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "station/main_window.hpp"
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
    bool bannerShown() const { return window->openFailureBanner()->isVisible() && window->banner()->isVisible(); }
    TemporarySettings settings;
    std::unique_ptr<MainWindow> window;
};
} // namespace

TEST_F(OpenFailure, ABadMazeIsSaidInTheWindow)
{
    QTemporaryDir dir;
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
    QTemporaryDir dir;
    window->session().openSerial(dir.filePath(QStringLiteral("ttyNothing")), 115200);
    ASSERT_TRUE(waitUntil([this] { return bannerShown(); }));
    EXPECT_TRUE(bannerText().contains(QStringLiteral("ttyNothing"))) << bannerText().toStdString();
    QTest::mouseClick(window->openFailureBanner()->dismissButton(), Qt::LeftButton);
    EXPECT_FALSE(window->openFailureBanner()->isVisible());
    EXPECT_FALSE(window->banner()->isVisible()) << shownBanners(); // it takes no room once empty
}
