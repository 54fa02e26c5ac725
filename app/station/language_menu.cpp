#include "station/language_menu.hpp"

#include <QActionGroup>
#include <QMenu>
#include <QStatusBar>

#include "station/station_settings.hpp"

namespace ronny::station {

namespace {
constexpr int kLanguageNoteMs = 15000;
}

LanguageMenu::LanguageMenu(QMenu *parent, StationSettings &settings, QStatusBar *status)
    : QObject(parent), menu_(parent->addMenu(tr("&Language"))), settings_(settings), status_(status)
{
    auto *choices = new QActionGroup(this);
    const LanguageChoice current = settings_.language();
    // The languages are named in their own words: a user who cannot read the
    // station's language still finds theirs.
    const std::pair<LanguageChoice, QString> offered[] = {
        {LanguageChoice::System, tr("&System language")},
        {LanguageChoice::English, QStringLiteral("&English")},
        {LanguageChoice::Swedish, QStringLiteral("S&venska")},
    };
    for (const auto &[choice, text] : offered) {
        QAction *action = menu_->addAction(text);
        action->setCheckable(true);
        action->setChecked(choice == current);
        action->setData(languageChoiceName(choice));
        choices->addAction(action);
    }
    connect(choices, &QActionGroup::triggered, this, &LanguageMenu::choose);
}

void LanguageMenu::choose(QAction *chosen)
{
    const LanguageChoice choice = languageChoiceFromName(chosen->data().toString());
    settings_.setLanguage(choice);
    settings_.sync();
    // The window speaks Swedish or English (any other language is English).
    const bool swedishNow = QLocale().language() == QLocale::Swedish;
    if ((localeOf(choice).language() == QLocale::Swedish) == swedishNow) {
        status_->clearMessage();
        return;
    }
    status_->showMessage(tr("The language changes at the next start of the station."), kLanguageNoteMs);
}

} // namespace ronny::station
