// No text of the Swedish window is left in English: the window, every
// panel (each tab chosen), every menu and the dialogs are made once in
// English and once with the Swedish translation, and their texts are
// compared in the order the widgets were made: each visible text differs
// from the English one unless all its words are on a short list (units,
// numbers, names such as Ronny, I2C, KP; words Swedish shares with
// English, such as "robot").
#include <QAbstractButton>
#include <QAbstractItemView>
#include <QComboBox>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMap>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSet>
#include <QTabBar>
#include <gtest/gtest.h>

#include "station/main_window.hpp"
#include "station/station_language.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/temporary_settings.hpp"
#include "widgets/about_dialog.hpp"
#include "widgets/keyboard_help_dialog.hpp"

using namespace ronny::station;
using namespace ronny::test;

namespace {

// One shown text and where it was found ("QLabel sensors/...: Mode:").
struct ShownText {
    QString where;
    QString text;
};

void addText(QList<ShownText> &texts, const QString &where, const QString &text)
{
    if (!text.trimmed().isEmpty()) {
        texts.push_back({where, text});
    }
}

void addMenu(QList<ShownText> &texts, const QMenu *menu, const QString &path)
{
    int index = 0;
    for (const QAction *action : menu->actions()) {
        const QString where = path + QStringLiteral(" > %1").arg(index++); // by place: the titles differ
        addText(texts, where, action->text());
        if (action->menu()) {
            addMenu(texts, action->menu(), where);
        }
    }
}

void addModelHeaders(QList<ShownText> &texts, const QAbstractItemView *view, const QString &where)
{
    const QAbstractItemModel *model = view->model();
    if (!model) {
        return;
    }
    for (int column = 0; column < model->columnCount(); ++column) {
        addText(texts, where + QStringLiteral(" header %1").arg(column),
                model->headerData(column, Qt::Horizontal).toString());
    }
}

// Every text a person can read in `root` and its children: labels, buttons,
// titles, place holders, list entries, tabs, table headers, tooltips, menus.
QList<ShownText> textsOf(const QWidget *root)
{
    QList<ShownText> texts;
    QList<const QWidget *> widgets{root};
    for (const QWidget *each : root->findChildren<QWidget *>()) {
        widgets.push_back(each);
    }
    int ordinal = 0;
    for (const QWidget *widget : widgets) {
        // The widget's place among its window's (both windows make them in
        // the same order) and its class.
        const QString where = QStringLiteral("%1 #%2").arg(QString::fromLatin1(widget->metaObject()->className())).arg(ordinal++);
        addText(texts, where + QStringLiteral(" tooltip"), widget->toolTip());
        addText(texts, where + QStringLiteral(" title"), widget->isWindow() ? widget->windowTitle() : QString());
        if (const auto *label = qobject_cast<const QLabel *>(widget)) {
            addText(texts, where, label->text());
        } else if (const auto *button = qobject_cast<const QAbstractButton *>(widget)) {
            addText(texts, where, button->text());
        } else if (const auto *group = qobject_cast<const QGroupBox *>(widget)) {
            addText(texts, where, group->title());
        } else if (const auto *edit = qobject_cast<const QLineEdit *>(widget)) {
            addText(texts, where + QStringLiteral(" placeholder"), edit->placeholderText());
        } else if (const auto *combo = qobject_cast<const QComboBox *>(widget)) {
            for (int item = 0; item < combo->count(); ++item) {
                addText(texts, where + QStringLiteral(" item %1").arg(item), combo->itemText(item));
            }
        } else if (const auto *tabs = qobject_cast<const QTabBar *>(widget)) {
            for (int tab = 0; tab < tabs->count(); ++tab) {
                addText(texts, where + QStringLiteral(" tab %1").arg(tab), tabs->tabText(tab));
            }
        } else if (const auto *dock = qobject_cast<const QDockWidget *>(widget)) {
            addText(texts, where + QStringLiteral(" dock"), dock->windowTitle());
        } else if (const auto *view = qobject_cast<const QAbstractItemView *>(widget)) {
            addModelHeaders(texts, view, where);
        } else if (const auto *bar = qobject_cast<const QMenuBar *>(widget)) {
            int index = 0;
            for (const QAction *action : bar->actions()) {
                const QString menuWhere = where + QStringLiteral(" menu %1").arg(index++);
                addText(texts, menuWhere, action->text());
                if (action->menu()) {
                    addMenu(texts, action->menu(), menuWhere);
                }
            }
        }
    }
    return texts;
}

// The window after each of its docks was raised (every tab rendered), and
// its dialogs.
QList<ShownText> everythingShown(TemporarySettings &settings)
{
    MainWindow window(settings.settings());
    window.resize(1280, 720);
    window.show();
    spin(100);
    for (QDockWidget *dock : window.findChildren<QDockWidget *>()) {
        dock->raise();
        spin(10);
    }
    QList<ShownText> texts = textsOf(&window);
    ronny::widgets::AboutDialog about(&window);
    texts += textsOf(&about);
    ronny::widgets::KeyboardHelpDialog keys({}, &window);
    texts += textsOf(&keys);
    return texts;
}

// Words that are the same in Swedish and English: units, names, keys,
// protocol words and the few words Swedish shares.
bool onlyAllowedWords(const QString &text)
{
    if (text.startsWith(QLatin1Char('/'))) {
        return true; // a path (a serial port)
    }
    static const QSet<QString> kAllowed = {
        // names and abbreviations
        QStringLiteral("Ronny"), QStringLiteral("I2C"), QStringLiteral("KP"), QStringLiteral("KD"),
        QStringLiteral("Qt"), QStringLiteral("PC"), QStringLiteral("IR"), QStringLiteral("RMS"),
        QStringLiteral("CSV"), QStringLiteral("PNG"), QStringLiteral("JSON"), QStringLiteral("SDL"),
        QStringLiteral("English"), QStringLiteral("Svenska"), QStringLiteral("UART"), QStringLiteral("Bluetooth"),
        // units
        QStringLiteral("mm"), QStringLiteral("m"), QStringLiteral("s"), QStringLiteral("min"), QStringLiteral("h"),
        QStringLiteral("Hz"), QStringLiteral("B"), QStringLiteral("kB"), QStringLiteral("baud"),
        QStringLiteral("msg"), QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("e"),
        // keys
        QStringLiteral("W"), QStringLiteral("A"), QStringLiteral("S"), QStringLiteral("D"), QStringLiteral("Q"),
        QStringLiteral("E"), QStringLiteral("Esc"), QStringLiteral("Ctrl"), QStringLiteral("Tab"),
        QStringLiteral("F2"),
        // protocol words the 2015 documents use in Swedish as well
        QStringLiteral("header"), QStringLiteral("Header"), QStringLiteral("standard"), QStringLiteral("robot"),
        QStringLiteral("Robot"), QStringLiteral("trim")};
    static const QRegularExpression kWord(QStringLiteral("[A-Za-zÅÄÖåäö]+[0-9]*"));
    auto words = kWord.globalMatch(QString(text).remove(QLatin1Char('&')));
    while (words.hasNext()) {
        if (!kAllowed.contains(words.next().captured())) {
            return false;
        }
    }
    return true;
}

} // namespace

TEST(SwedishTexts, EveryShownTextDiffersFromTheEnglishOne)
{
    TemporarySettings englishSettings;
    const QList<ShownText> english = everythingShown(englishSettings);

    const StationLanguage swedish = useLanguage(localeOf(LanguageChoice::Swedish));
    ASSERT_FALSE(swedish.note.has_value()) << swedish.note->toStdString();
    TemporarySettings swedishSettings;
    const QList<ShownText> inSwedish = everythingShown(swedishSettings);
    QLocale::setDefault(localeOf(LanguageChoice::English));

    // The same places in both windows; a text one of them has alone (the
    // tooltip of a label elided in Swedish only) is not compared.
    QMap<QString, QString> swedishAt;
    for (const ShownText &shown : inSwedish) {
        swedishAt.insert(shown.where, shown.text);
    }
    int same = 0;
    int compared = 0;
    for (const ShownText &shown : english) {
        const auto found = swedishAt.constFind(shown.where);
        if (found == swedishAt.constEnd()) {
            continue;
        }
        ++compared;
        if (*found == shown.text && !onlyAllowedWords(shown.text)) {
            ADD_FAILURE() << "not translated: " << shown.where.toStdString() << ": \"" << shown.text.toStdString()
                          << "\"";
            ++same;
        }
    }
    EXPECT_GE(compared, english.size() * 95 / 100) << "the two windows are made differently";
    ASSERT_GT(compared, 150);
    std::printf("%d texts compared, %d left in English\n", compared, same);
}
