// The station's window: the panels around one Session (app/link), which owns
// the link, the recording and the models. The window shows what the session
// reports, turns the user's intent into session calls (open, close, send)
// and keeps the settings.
#ifndef RONNY_STATION_MAIN_WINDOW_HPP
#define RONNY_STATION_MAIN_WINDOW_HPP

#include <QDockWidget>
#include <QMainWindow>

#include "link/port_watcher.hpp"
#include "link/session.hpp"
#include "station/station_settings.hpp"
#include "widgets/connection_bar.hpp"
#include "widgets/link_status_bar.hpp"
#include "widgets/map_panel.hpp"
#include "widgets/protocol_inspector.hpp"
#include "widgets/replay_controls.hpp"
#include "widgets/sensor_panel.hpp"
#include "widgets/sensor_plot_panel.hpp"
#include "widgets/session_list.hpp"
#include "widgets/sim_controls.hpp"
#include "widgets/teleop_controller.hpp"
#include "widgets/teleop_pad.hpp"
#include "widgets/tuning_panel.hpp"

namespace ronny::station {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(StationSettings &settings, QWidget *parent = nullptr);

    link::Session &session() { return session_; }
    // Starts an autonomous mission of the simulated robot as a user does:
    // the robot's switch to autonomous, then its start button.
    void startSimulatedMission();

    widgets::TeleopController &teleop() { return *teleop_; }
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

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void buildDocks();
    void buildMenus();
    void connectSession();
    void chooseReplayFile();
    void onOpenRequested(const QString &port, qint32 baud);
    // Shows the controls that belong to the new link (none: closed).
    void showLink(link::Link *link);
    void onLinkState(link::LinkState state, const QString &text);
    void showOpenFailure(const QString &reason);
    void updateSendingPermission();
    void saveLayout();

    StationSettings &settings_;
    link::Session session_;
    link::PortWatcher portWatcher_;
    widgets::TeleopController *teleop_;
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
    QDockWidget *replayDock_ = nullptr;
};

} // namespace ronny::station

#endif
