// The station's language: the Swedish translation built into the program
// turns the window's texts and numbers Swedish; a translation file that is
// missing or damaged leaves them English and says so; View > Language
// remembers the choice.
#include <QAction>
#include <QCoreApplication>
#include <QFile>
#include <QMenu>
#include <QStatusBar>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "station/language_menu.hpp"
#include "station/station_language.hpp"
#include "tests/support/temporary_settings.hpp"
#include "widgets/clock_text.hpp"

using namespace ronny::station;

namespace {

// The File menu's title as the main window asks for it (its class's full
// name is the context).
QString fileMenuTitle() { return QCoreApplication::translate("ronny::station::MainWindow", "&File"); }

// Each test leaves the application English, as the other tests expect it.
class StationLanguageTest : public ::testing::Test {
protected:
    void TearDown() override { QLocale::setDefault(localeOf(LanguageChoice::English)); }
};

void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(bytes);
}

QByteArray swedishQmBytes()
{
    QFile qm(swedishTranslationFile());
    return qm.open(QIODevice::ReadOnly) ? qm.readAll() : QByteArray();
}

} // namespace

TEST_F(StationLanguageTest, SwedishTurnsTextsAndNumbersSwedish)
{
    const StationLanguage language = useLanguage(localeOf(LanguageChoice::Swedish));
    ASSERT_FALSE(language.note.has_value()) << language.note->toStdString();
    ASSERT_NE(language.translator, nullptr);
    EXPECT_EQ(fileMenuTitle(), QStringLiteral("&Arkiv"));
    // The seed's own words: the drive command and the sensor's name.
    EXPECT_EQ(QCoreApplication::translate("DriveCommand", "rotate left"), QStringLiteral("rotera vänster"));
    EXPECT_EQ(QCoreApplication::translate("IrSensors", "left rear"), QStringLiteral("vänster bak"));
    EXPECT_EQ(QLocale().toString(5.25, 'f', 2), QStringLiteral("5,25"));
    EXPECT_EQ(ronny::widgets::clockText(uint64_t{65'200'000}), QStringLiteral("1:05,2"));
}

TEST_F(StationLanguageTest, EnglishNeedsNoTranslation)
{
    const StationLanguage language = useLanguage(localeOf(LanguageChoice::English));
    EXPECT_FALSE(language.note.has_value());
    EXPECT_EQ(language.translator, nullptr);
    EXPECT_EQ(fileMenuTitle(), QStringLiteral("&File"));
    EXPECT_EQ(ronny::widgets::clockText(uint64_t{65'200'000}), QStringLiteral("1:05.2"));
}

TEST_F(StationLanguageTest, MissingTranslationFallsBackToEnglishWithANote)
{
    QTemporaryDir folder;
    const QString missing = folder.filePath(QStringLiteral("ronny_station_sv.qm"));
    const StationLanguage language = useLanguage(localeOf(LanguageChoice::Swedish), missing);
    ASSERT_TRUE(language.note.has_value());
    EXPECT_TRUE(language.note->contains(missing));
    EXPECT_TRUE(language.note->contains(QStringLiteral("is missing")));
    EXPECT_TRUE(language.note->contains(QStringLiteral("speaks English")));
    EXPECT_EQ(language.translator, nullptr);
    EXPECT_EQ(fileMenuTitle(), QStringLiteral("&File"));
    EXPECT_EQ(QLocale().toString(5.25, 'f', 2), QStringLiteral("5.25"));
}

TEST_F(StationLanguageTest, DamagedTranslationFallsBackToEnglishWithANote)
{
    const QByteArray good = swedishQmBytes();
    ASSERT_GT(good.size(), 64);
    QTemporaryDir folder;
    // Not a .qm at all, an empty file, and a real one cut short after its
    // magic number.
    const QByteArray damaged[] = {QByteArray("this is no translation\n"), QByteArray(), good.left(20)};
    for (const QByteArray &bytes : damaged) {
        const QString path = folder.filePath(QStringLiteral("ronny_station_sv.qm"));
        writeFile(path, bytes);
        const StationLanguage language = useLanguage(localeOf(LanguageChoice::Swedish), path);
        ASSERT_TRUE(language.note.has_value()) << bytes.size() << " bytes";
        EXPECT_TRUE(language.note->contains(QStringLiteral("is damaged")));
        EXPECT_EQ(language.translator, nullptr);
        EXPECT_EQ(fileMenuTitle(), QStringLiteral("&File"));
        EXPECT_EQ(QLocale().decimalPoint(), QStringLiteral("."));
    }
}

TEST_F(StationLanguageTest, TheLanguageMenuRemembersTheChoice)
{
    ronny::test::TemporarySettings temporary;
    EXPECT_EQ(temporary.settings().language(), LanguageChoice::System);
    QMenu view;
    QStatusBar status;
    LanguageMenu menu(&view, temporary.settings(), &status);
    const QList<QAction *> choices = menu.menu()->actions();
    ASSERT_EQ(choices.size(), 3);
    EXPECT_TRUE(choices[0]->isChecked()); // System
    choices[2]->trigger();                // Svenska
    EXPECT_TRUE(choices[2]->isChecked());
    EXPECT_FALSE(choices[0]->isChecked());
    EXPECT_EQ(temporary.reopen()->language(), LanguageChoice::Swedish);
    EXPECT_TRUE(status.currentMessage().contains(QStringLiteral("next start")));
    choices[1]->trigger(); // English, the language the window speaks now
    EXPECT_EQ(temporary.reopen()->language(), LanguageChoice::English);
    EXPECT_TRUE(status.currentMessage().isEmpty());
}
