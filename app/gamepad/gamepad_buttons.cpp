#include "gamepad/gamepad_buttons.hpp"

#include <QCoreApplication>

namespace ronny::gamepad {

QString deadManName()
{
    return QCoreApplication::translate("ronny::gamepad", "the right shoulder button (RB, R1, R)");
}

QString stopButtonName()
{
    return QCoreApplication::translate("ronny::gamepad", "the right face button (B, circle, A)");
}

} // namespace ronny::gamepad
