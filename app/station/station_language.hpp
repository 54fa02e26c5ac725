// The language the station speaks: the desktop's (its locale: LANG,
// LC_MESSAGES) unless View > Language chose English or Swedish. The Swedish
// texts are Qt Linguist's app/station/translations/ronny_station_sv.ts,
// built into the program as a .qm resource. A translation that is missing
// or damaged leaves the station in English, with a note on stderr.
// Numbers, distances and times follow the chosen language too
// (QLocale::setDefault: every QLocale() formats them that way).
#ifndef RONNY_STATION_STATION_LANGUAGE_HPP
#define RONNY_STATION_STATION_LANGUAGE_HPP

#include <QLocale>
#include <QString>
#include <QTranslator>
#include <memory>
#include <optional>

namespace ronny::station {

// What View > Language offers; remembered by its name in StationSettings.
enum class LanguageChoice { System, English, Swedish };

QString languageChoiceName(LanguageChoice choice);
// Unknown names (a hand-edited settings file) are the desktop's language.
LanguageChoice languageChoiceFromName(const QString &name);

// The locale a choice stands for: System is QLocale::system().
QLocale localeOf(LanguageChoice choice);

// The compiled Swedish translation inside the program.
QString swedishTranslationFile();

// Finds a translation by its context in the .ts: lupdate names a context by
// the bare class name (it does not read the nested namespace definitions,
// `namespace ronny::station {`), while tr() asks for the class's full name
// ("ronny::station::MainWindow"); a qualified context that is not found is
// looked up again by its last part.
class StationTranslator : public QTranslator {
public:
    using QTranslator::QTranslator;
    QString translate(const char *context, const char *sourceText, const char *disambiguation = nullptr,
                      int n = -1) const override;
};

// What useLanguage did: the translator it installed (none for English;
// destroying it takes its texts out of the application again) and the note
// for stderr when the translation could not be used.
struct StationLanguage {
    std::unique_ptr<QTranslator> translator;
    std::optional<QString> note;
};

// Sets the default locale to `locale` and, when it is Swedish, installs the
// translation in `qmFile`; one that is missing or damaged leaves the texts
// and the numbers English, with the note saying why.
StationLanguage useLanguage(const QLocale &locale, const QString &qmFile = swedishTranslationFile());

} // namespace ronny::station

#endif
