#include "tests/support/temporary_settings.hpp"

namespace ronny::test {

TemporarySettings::TemporarySettings()
    : settings_(std::make_unique<station::StationSettings>(
          std::make_unique<QSettings>(dir_.filePath(QStringLiteral("station.ini")), QSettings::IniFormat)))
{
}

QString TemporarySettings::path() const { return dir_.filePath(QStringLiteral("station.ini")); }

std::unique_ptr<station::StationSettings> TemporarySettings::reopen() const
{
    settings_->sync();
    return std::make_unique<station::StationSettings>(std::make_unique<QSettings>(path(), QSettings::IniFormat));
}

} // namespace ronny::test
