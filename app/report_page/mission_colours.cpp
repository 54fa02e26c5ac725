#include "report_page/mission_colours.hpp"

namespace ronny::report_page {

namespace {
// Mid-lightness hues (after the common ten-colour set of plots): each is
// readable against white and against a dark grey.
const QColor kMissionBlue(0x1f, 0x77, 0xb4);
const QColor kMissionOrange(0xff, 0x7f, 0x0e);
const QColor kMissionGreen(0x2c, 0xa0, 0x2c);
const QColor kMissionRed(0xd6, 0x27, 0x28);
const QColor kMissionPurple(0x94, 0x67, 0xbd);
const QColor kMissionBrown(0x8c, 0x56, 0x4b);
const QColor kMissionPink(0xe3, 0x77, 0xc2);
const QColor kMissionGrey(0x7f, 0x7f, 0x7f);
const QColor kMissionOlive(0xbc, 0xbd, 0x22);
const QColor kMissionCyan(0x17, 0xbe, 0xcf);
const QColor kMissionWine(0x8c, 0x2d, 0x4b);
} // namespace

QColor eventColour(mission::EventKind kind)
{
    using mission::EventKind;
    switch (kind) {
    case EventKind::MissionStart:
    case EventKind::MissionEnd: return kMissionPurple;
    case EventKind::PhaseChange: return kMissionCyan;
    case EventKind::StartLine: return kMissionOlive;
    case EventKind::GoalFound:
    case EventKind::SuppliesPickedUp:
    case EventKind::SuppliesDropped: return kMissionGreen;
    case EventKind::ModeAutonomous:
    case EventKind::ModeManual: return kMissionBlue;
    case EventKind::LinkSilent:
    case EventKind::LinkBack: return kMissionOrange;
    case EventKind::Collision:
    case EventKind::ImplausibleReadings:
    case EventKind::Calibration:
    case EventKind::DecoderErrors: return kMissionRed;
    case EventKind::SuspectFrames: return kMissionPink;
    case EventKind::Damage: return kMissionWine;
    }
    return kMissionGrey;
}

QColor phaseColour(mission::Phase phase)
{
    using mission::Phase;
    switch (phase) {
    case Phase::IDLE: return kMissionGrey;
    case Phase::ENTER_MAZE: return kMissionCyan;
    case Phase::SEARCH: return kMissionBlue;
    case Phase::RETURN: return kMissionPurple;
    case Phase::GRAB_PACKAGE: return kMissionOlive;
    case Phase::NAVIGATE_TO_GOAL: return kMissionGreen;
    case Phase::DROP_PACKAGE: return kMissionBrown;
    case Phase::END: return kMissionPink;
    case Phase::DONE: return kMissionGrey;
    case Phase::ABORTED_MANUAL_SWITCH:
    case Phase::ABORTED_COLLISION:
    case Phase::ABORTED_STALL: return kMissionRed;
    case Phase::MANUAL: return kMissionOrange;
    }
    return kMissionGrey;
}

} // namespace ronny::report_page
