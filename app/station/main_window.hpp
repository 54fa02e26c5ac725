// The station's window: the panels around one Session (app/link), which owns
// the link, the recording and the models. The window shows what the session
// reports, turns the user's intent into session calls (open, close, send)
// and keeps the settings.
//
// Layout (app/station/README.md): the map is the central widget under a
// banner area and takes the window's whole height; right of it the top
// panel (the connection bar, and a replay's controls while replaying) and
// the docks in one or two columns (dock_arrangement.hpp). Every dock but the
// top panel scrolls, closes, floats and tabs; the View menu shows them again
// and resets the layout, which is kept per screen size. The teleop pad
// shrinks to a strip while the robot reports autonomous mode.
#ifndef RONNY_STATION_MAIN_WINDOW_HPP
#define RONNY_STATION_MAIN_WINDOW_HPP

#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QToolBar>

#include "link/port_watcher.hpp"
#include "session/session.hpp"
#include "station/dock_arrangement.hpp"
#include "station/station_settings.hpp"
#include "widgets/banner_area.hpp"
#include "widgets/connection_bar.hpp"
#include "widgets/dialect_notice.hpp"
#include "widgets/event_timeline_view.hpp"
#include "widgets/link_status_bar.hpp"
#include "widgets/map_panel.hpp"
#include "widgets/message_banner.hpp"
#include "station/mission_reports.hpp"
#include "widgets/mission_strip.hpp"
#include "widgets/protocol_inspector.hpp"
#include "widgets/replay_controls.hpp"
#include "widgets/run_overlay.hpp"
#include "widgets/sensor_panel.hpp"
#include "widgets/sensor_plot_panel.hpp"
#include "widgets/session_list.hpp"
#include "widgets/sim_controls.hpp"
#include "station/gamepad_driving.hpp"
#include "widgets/teleop_controller.hpp"
#include "widgets/teleop_pad.hpp"
#include "widgets/tuning_panel.hpp"

namespace ronny::station {

class BringupDialog;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(StationSettings &settings, QWidget *parent = nullptr);

    session::Session &session() { return session_; }
    // Starts an autonomous mission of the simulated robot as a user does:
    // the robot's switch to autonomous, then its start button.
    void startSimulatedMission();

    widgets::TeleopController &teleop() { return *teleop_; }
    GamepadDriving &gamepad() { return *gamepad_; }
    QLabel *gamepadStatus() const { return gamepadStatus_; }
    widgets::ConnectionBar *connectionBar() const { return connection_; }
    widgets::LinkStatusBar *linkStatusBar() const { return statusBar_; }
    widgets::MapPanel *mapPanel() const { return mapPanel_; }
    widgets::SensorPanel *sensorPanel() const { return sensorPanel_; }
    widgets::TuningPanel *tuningPanel() const { return tuning_; }
    widgets::TeleopPad *teleopPad() const { return teleopPad_; }
    widgets::SimControls *simControls() const { return simControls_; }
    widgets::ReplayControls *replayControls() const { return replayControls_; }
    widgets::SensorPlotPanel *sensorPlotPanel() const { return plotPanel_; }
    widgets::ProtocolInspector *protocolInspector() const { return inspector_; }
    widgets::SessionList *sessionList() const { return sessionList_; }
    // The mission at a glance, in the top panel (always shown).
    widgets::MissionStrip *missionStrip() const { return missionStrip_; }
    // What happened when: the live session's mission timeline, or a whole
    // replayed recording's (a click seeks the replay there).
    widgets::EventTimelineView *eventList() const { return eventList_; }
    // The mission reports saved beside the recordings (Mission > Mission report).
    MissionReports *missionReports() const { return missionReports_; }
    // Robot > Bring-up...: the guided bring-up, made at the first use.
    void openBringup();
    BringupDialog *bringup() const { return bringup_; }
    // The window of runs side by side, once the session list's Compare
    // runs opened it (nothing before).
    widgets::RunOverlay *runOverlay() const { return runOverlay_; }
    // A replay's controls, in the top panel while a replay is open.
    QToolBar *replayToolBar() const { return replayToolBar_; }
    // The docks by object name: "top" (the top panel), "teleop", "sensors",
    // "events", "tuning", "simulator", "sensor-history", "inspector",
    // "sessions".
    QDockWidget *dock(const QString &name) const;

    // Notices above the map (a lost link, stale values, a failed recording):
    // banner()->addBanner(widget); the area is hidden while it holds none.
    widgets::BannerArea *banner() const { return banner_; }
    // The banner that says why the last open failed (hidden: none failed).
    widgets::MessageBanner *openFailureBanner() const { return openFailure_; }
    // The banner that offers the other dialect when the bytes read as it.
    widgets::DialectNotice *dialectNotice() const { return dialectNotice_; }
    // The dialect of the serial ports opened from now on, as if chosen in
    // the connection bar.
    void useDialect(ronny_dialect dialect);
    // Adds a permanent field to the status bar, left of the link's state and
    // traffic (which stay rightmost); `stretch` as in QStatusBar.
    void addStatusField(QWidget *field, int stretch = 0);
    // The permanent status-bar fields, left to right.
    QList<QWidget *> statusFields() const { return statusFields_; }

    // The default arrangement and sizes for the window's current size.
    void resetLayout();
    // Shows the window as the program opens it: as it was last time on a
    // screen of this size, else maximised (on screens up to full HD, where
    // every pixel counts) or at 90 % of a bigger one.
    void showForScreen();

protected:
    void showEvent(QShowEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    QWidget *buildTopPanel();
    void buildDocks();
    StationDocks stationDocks() const;
    // The teleop dock's height follows the pad (a strip in autonomous mode).
    void fitTeleopDock();
    int teleopPadHeight() const;
    void shapeTeleopPad();
    void fitTopPanel();
    void buildMenus();
    void buildTabOrder();
    void applyDefaultSizes();
    void restoreLayout();
    QSize screenSize() const;
    void connectSession();
    void chooseReplayFile();
    void onOpenRequested(const QString &port, qint32 baud);
    // Shows the controls that belong to the new link (none: closed).
    void showLink(link::Link *link);
    void onLinkState(link::LinkState state, const QString &text);
    void showOpenFailure(const QString &reason);
    void updateSendingPermission();
    void saveLayout();
    void compareRuns(const QStringList &paths);
    void showMissionStatus();
    void showEvents();
    void showReplayEvents(link::ReplayLink *replay);
    void showLinkHealth();

    StationSettings &settings_;
    session::Session session_;
    link::PortWatcher portWatcher_;
    widgets::TeleopController *teleop_;
    GamepadDriving *gamepad_;
    QLabel *gamepadStatus_;
    widgets::ConnectionBar *connection_;
    widgets::LinkStatusBar *statusBar_;
    widgets::MapPanel *mapPanel_;
    widgets::SensorPanel *sensorPanel_;
    widgets::TeleopPad *teleopPad_;
    widgets::TuningPanel *tuning_;
    widgets::SimControls *simControls_;
    widgets::ReplayControls *replayControls_;
    widgets::SensorPlotPanel *plotPanel_;
    widgets::ProtocolInspector *inspector_;
    widgets::SessionList *sessionList_;
    widgets::RunOverlay *runOverlay_ = nullptr;
    widgets::MissionStrip *missionStrip_;
    widgets::EventTimelineView *eventList_;
    MissionReports *missionReports_ = nullptr;
    widgets::BannerArea *banner_;
    widgets::MessageBanner *openFailure_;
    widgets::DialectNotice *dialectNotice_;
    QToolBar *replayToolBar_ = nullptr;
    QString replayShown_; // what the Robot field says while a replay is open
    QList<QDockWidget *> docks_;
    QList<QWidget *> statusFields_;
    DockColumns arrangedColumns_ = DockColumns::Two;
    bool defaultSizesPending_ = false; // the default layout: dock sizes follow the window
    bool layoutRestored_ = false;
    bool tabOrderBuilt_ = false;
    BringupDialog *bringup_ = nullptr;
};

} // namespace ronny::station

#endif
