// Gain sets: the regulator's KP, KD and motor trim kept under a name, so a
// team can go back to the settings that drove best. Each set is a small
// JSON file of its own in the station's data folder (gain-sets/NAME.json):
//
//   {"name": "long corridors", "kp": 3200, "kd": 4640, "trim": 4,
//    "saved": "2026-05-17T09:30:00"}
//
// A file is read with the very rules typed values are checked by
// (tuning_input.hpp); a file that breaks them, is no JSON or is larger than
// kMaxGainSetBytes is refused with the reason, and never stops the others
// from being listed.
#ifndef RONNY_WIDGETS_GAIN_SET_HPP
#define RONNY_WIDGETS_GAIN_SET_HPP

#include <QByteArray>
#include <QDateTime>
#include <QList>
#include <QString>
#include <optional>

namespace ronny::widgets {

constexpr qint64 kMaxGainSetBytes = 4096;
constexpr int kMaxGainSetNameLength = 64;

struct GainSet {
    QString name;
    int kp = 0; // as gains: 3200, not the byte 100
    int kd = 0;
    int trim = 0;
    QDateTime saved;

    // "KP 3200, KD 4640, trim 4".
    QString values() const;
};

struct GainSetFile {
    QString path;
    std::optional<GainSet> set; // empty when refused
    QString problem;            // why it is refused
};

// The JSON of a set (what its file holds).
QByteArray gainSetJson(const GainSet &set);
// The set in `json`, or why it is none.
GainSetFile parseGainSet(const QByteArray &json);
// Why a name cannot be a set's name; empty when it can.
QString gainSetNameProblem(const QString &name);

// The folder of the gain sets (made when the first set is saved).
class GainSetFolder {
public:
    explicit GainSetFolder(QString directory = {}) : directory_(std::move(directory)) {}

    QString directory() const { return directory_; }
    // Every *.json file of the folder, by name; refused ones with the reason.
    QList<GainSetFile> list() const;
    // Stores the set as its name's file, replacing a set of the same name.
    // Returns why it could not (a bad name, another set's file by that name,
    // a folder that cannot be written); empty when saved, with the file in
    // `savedPath`.
    QString save(const GainSet &set, QString *savedPath = nullptr) const;
    // The file a set of this name is kept in.
    QString pathFor(const QString &name) const;

private:
    QString directory_;
};

GainSetFile readGainSetFile(const QString &path);

} // namespace ronny::widgets

#endif
