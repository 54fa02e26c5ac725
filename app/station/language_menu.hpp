// View > Language: System (the desktop's locale), English, Svenska. The
// choice is remembered in StationSettings and takes effect at the next start
// of the station (the window's texts are made once); the status line says
// so when the choice differs from the language the window speaks now.
#ifndef RONNY_STATION_LANGUAGE_MENU_HPP
#define RONNY_STATION_LANGUAGE_MENU_HPP

#include <QObject>

class QAction;
class QMenu;
class QStatusBar;

namespace ronny::station {

class StationSettings;

class LanguageMenu : public QObject {
    Q_OBJECT
public:
    // Adds the submenu to `parent`; `status` shows the "next start" note.
    LanguageMenu(QMenu *parent, StationSettings &settings, QStatusBar *status);

    QMenu *menu() const { return menu_; }

private:
    void choose(QAction *chosen);

    QMenu *menu_;
    StationSettings &settings_;
    QStatusBar *status_;
};

} // namespace ronny::station

#endif
