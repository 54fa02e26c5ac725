#include "sim/package.hpp"

namespace ronny::sim {

void Package::clawClosed(Point clawPoint, bool inStartArea)
{
    if (place_ == PackagePlace::StartArea && inStartArea) {
        place_ = PackagePlace::InClaw;
        position_ = clawPoint;
        pickedUp_ = true;
    }
}

void Package::clawOpened(Point clawPoint)
{
    if (place_ == PackagePlace::InClaw) {
        place_ = PackagePlace::OnFloor;
        position_ = clawPoint;
        ++drops_;
    }
}

} // namespace ronny::sim
