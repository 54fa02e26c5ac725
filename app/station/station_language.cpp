#include "station/station_language.hpp"

#include <QCoreApplication>
#include <QFileInfo>

namespace ronny::station {

QString languageChoiceName(LanguageChoice choice)
{
    switch (choice) {
    case LanguageChoice::English:
        return QStringLiteral("en");
    case LanguageChoice::Swedish:
        return QStringLiteral("sv");
    case LanguageChoice::System:
        break;
    }
    return QStringLiteral("system");
}

LanguageChoice languageChoiceFromName(const QString &name)
{
    if (name == QLatin1String("en")) {
        return LanguageChoice::English;
    }
    if (name == QLatin1String("sv")) {
        return LanguageChoice::Swedish;
    }
    return LanguageChoice::System;
}

QLocale localeOf(LanguageChoice choice)
{
    switch (choice) {
    case LanguageChoice::English:
        return QLocale(QLocale::English, QLocale::UnitedStates);
    case LanguageChoice::Swedish:
        return QLocale(QLocale::Swedish, QLocale::Sweden);
    case LanguageChoice::System:
        break;
    }
    return QLocale::system();
}

QString swedishTranslationFile() { return QStringLiteral(":/i18n/ronny_station_sv.qm"); }

QString StationTranslator::translate(const char *context, const char *sourceText, const char *disambiguation,
                                     int n) const
{
    QString found = QTranslator::translate(context, sourceText, disambiguation, n);
    if (!found.isEmpty() || context == nullptr) {
        return found;
    }
    const QByteArray qualified(context);
    const qsizetype separator = qualified.lastIndexOf("::");
    if (separator < 0) {
        return found;
    }
    const QByteArray bare = qualified.mid(separator + 2);
    return QTranslator::translate(bare.constData(), sourceText, disambiguation, n);
}

StationLanguage useLanguage(const QLocale &locale, const QString &qmFile)
{
    QLocale::setDefault(locale);
    if (locale.language() != QLocale::Swedish) {
        return {}; // the texts are written in English
    }
    auto translator = std::make_unique<StationTranslator>();
    // A file cut short may load as a translation without a single text.
    if (!translator->load(qmFile) || translator->isEmpty()) {
        QLocale::setDefault(localeOf(LanguageChoice::English)); // the numbers as the texts
        const QString why = QFileInfo::exists(qmFile) ? QStringLiteral("is damaged") : QStringLiteral("is missing");
        return {nullptr, QStringLiteral("ronny-station: the Swedish translation %1 %2; the station speaks English.\n")
                             .arg(qmFile, why)};
    }
    QCoreApplication::installTranslator(translator.get());
    return {std::move(translator), std::nullopt};
}

} // namespace ronny::station
