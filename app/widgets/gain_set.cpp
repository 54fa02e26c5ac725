#include "widgets/gain_set.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QObject>
#include <QSaveFile>
#include <cmath>

#include "widgets/tuning_input.hpp"

namespace ronny::widgets {

namespace {
// A JSON value as a whole number, or why it is none.
std::optional<int> wholeNumberOf(const QJsonObject &object, const QString &key, QString *problem)
{
    const QJsonValue value = object.value(key);
    if (value.isUndefined()) {
        *problem = QCoreApplication::translate("GainSet", "\"%1\" is missing").arg(key);
        return std::nullopt;
    }
    const double number = value.toDouble(std::nan(""));
    if (!value.isDouble() || number != std::floor(number) || std::abs(number) > 1e6) {
        *problem = QCoreApplication::translate("GainSet", "\"%1\" must be a whole number").arg(key);
        return std::nullopt;
    }
    return static_cast<int>(number);
}

// A value checked as if typed into its field: the same rules, the same words.
std::optional<int> checkedValue(const QJsonObject &object, const QString &key, TuningInput (*parse)(const QString &),
                                QString *problem)
{
    const auto number = wholeNumberOf(object, key, problem);
    if (!number) {
        return std::nullopt;
    }
    const TuningInput input = parse(QString::number(*number));
    if (!input.accepted()) {
        *problem = QCoreApplication::translate("GainSet", "\"%1\" %2: %3").arg(key).arg(*number).arg(input.message);
        return std::nullopt;
    }
    return number;
}

QString tooLargeForAGainSet(qint64 bytes)
{
    return QCoreApplication::translate("GainSet", "%1, larger than a gain set (%2 at most)")
        .arg(QLocale().formattedDataSize(bytes), QLocale().formattedDataSize(kMaxGainSetBytes));
}

// A file name of letters, digits, '-', '_' and spaces from any name.
QString fileNameFor(const QString &name)
{
    QString base;
    for (const QChar c : name.trimmed()) {
        base += c.isLetterOrNumber() || c == u'-' || c == u'_' || c == u' ' ? c : QChar(u'_');
    }
    return base + QStringLiteral(".json");
}
} // namespace

QString GainSet::values() const { return QCoreApplication::translate("GainSet", "KP %1, KD %2, trim %3").arg(kp).arg(kd).arg(trim); }

QString gainSetNameProblem(const QString &name)
{
    if (name.trimmed().isEmpty()) {
        return QCoreApplication::translate("GainSet", "Give the set a name.");
    }
    if (name.size() > kMaxGainSetNameLength) {
        return QCoreApplication::translate("GainSet", "A name has at most %1 characters.").arg(kMaxGainSetNameLength);
    }
    if (name.contains(u'\n') || name.contains(u'\r')) {
        return QCoreApplication::translate("GainSet", "A name is one line.");
    }
    return {};
}

QByteArray gainSetJson(const GainSet &set)
{
    QJsonObject object;
    object.insert(QStringLiteral("name"), set.name.trimmed());
    object.insert(QStringLiteral("kp"), set.kp);
    object.insert(QStringLiteral("kd"), set.kd);
    object.insert(QStringLiteral("trim"), set.trim);
    if (set.saved.isValid()) {
        object.insert(QStringLiteral("saved"), set.saved.toString(Qt::ISODate));
    }
    return QJsonDocument(object).toJson(QJsonDocument::Indented);
}

GainSetFile parseGainSet(const QByteArray &json)
{
    GainSetFile file;
    if (json.size() > kMaxGainSetBytes) {
        file.problem = tooLargeForAGainSet(json.size());
        return file;
    }
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError) {
        file.problem = QCoreApplication::translate("GainSet", "not JSON: %1 at byte %2").arg(error.errorString()).arg(error.offset);
        return file;
    }
    if (!document.isObject()) {
        file.problem = QCoreApplication::translate("GainSet", "not a gain set: the JSON is no object");
        return file;
    }
    const QJsonObject object = document.object();
    GainSet set;
    set.name = object.value(QStringLiteral("name")).toString();
    const QString nameProblem = gainSetNameProblem(set.name);
    if (!nameProblem.isEmpty()) {
        file.problem = QCoreApplication::translate("GainSet", "\"name\": %1").arg(nameProblem);
        return file;
    }
    const auto kp = checkedValue(object, QStringLiteral("kp"), parseGain, &file.problem);
    const auto kd = kp ? checkedValue(object, QStringLiteral("kd"), parseGain, &file.problem) : std::nullopt;
    const auto trim = kd ? checkedValue(object, QStringLiteral("trim"), parseMotorTrim, &file.problem) : std::nullopt;
    if (!trim) {
        return file;
    }
    set.kp = *kp;
    set.kd = *kd;
    set.trim = *trim;
    set.saved = QDateTime::fromString(object.value(QStringLiteral("saved")).toString(), Qt::ISODate);
    file.set = set;
    return file;
}

GainSetFile readGainSetFile(const QString &path)
{
    GainSetFile file;
    QFile input(path);
    if (input.size() > kMaxGainSetBytes) {
        file.problem = tooLargeForAGainSet(input.size()); // not even read
    } else if (!input.open(QIODevice::ReadOnly)) {
        file.problem = QCoreApplication::translate("GainSet", "cannot read it: %1").arg(input.errorString());
    } else {
        file = parseGainSet(input.readAll());
    }
    file.path = path;
    return file;
}

QString GainSetFolder::pathFor(const QString &name) const { return QDir(directory_).filePath(fileNameFor(name)); }

QList<GainSetFile> GainSetFolder::list() const
{
    QList<GainSetFile> files;
    if (directory_.isEmpty()) {
        return files;
    }
    const QDir dir(directory_);
    for (const QString &name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
        files << readGainSetFile(dir.filePath(name));
    }
    return files;
}

QString GainSetFolder::save(const GainSet &set, QString *savedPath) const
{
    const QString nameProblem = gainSetNameProblem(set.name);
    if (!nameProblem.isEmpty()) {
        return nameProblem;
    }
    if (directory_.isEmpty()) {
        return QCoreApplication::translate("GainSet", "The station has no data folder for gain sets.");
    }
    const QString path = pathFor(set.name);
    if (QFile::exists(path)) {
        const GainSetFile existing = readGainSetFile(path);
        if (existing.set && existing.set->name != set.name.trimmed()) {
            return QCoreApplication::translate("GainSet", "The set \"%1\" is kept in %2 already; choose another name.")
                .arg(existing.set->name, QFileInfo(path).fileName());
        }
    }
    if (!QDir().mkpath(directory_)) {
        return QCoreApplication::translate("GainSet", "cannot make the folder %1").arg(QDir::toNativeSeparators(directory_));
    }
    const QByteArray json = gainSetJson(set);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit()) {
        return QCoreApplication::translate("GainSet", "cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
    }
    if (savedPath) {
        *savedPath = path;
    }
    return {};
}

} // namespace ronny::widgets
