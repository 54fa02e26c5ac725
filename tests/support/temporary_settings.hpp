// Station settings in an INI file inside a temporary folder that the object
// owns, so tests never touch the user's settings.
#ifndef RONNY_TESTS_SUPPORT_TEMPORARY_SETTINGS_HPP
#define RONNY_TESTS_SUPPORT_TEMPORARY_SETTINGS_HPP

#include <QTemporaryDir>
#include <memory>

#include "station/station_settings.hpp"

namespace ronny::test {

class TemporarySettings {
public:
    TemporarySettings();
    station::StationSettings &settings() { return *settings_; }
    QString path() const;
    // A second reader of the same file (what the next run would see).
    std::unique_ptr<station::StationSettings> reopen() const;

private:
    QTemporaryDir dir_;
    std::unique_ptr<station::StationSettings> settings_;
};

} // namespace ronny::test

#endif
