// The station's window: it owns the models and the current link, connects
// link -> models -> widgets and user intent -> link, and keeps the settings.
#ifndef RONNY_STATION_MAIN_WINDOW_HPP
#define RONNY_STATION_MAIN_WINDOW_HPP

#include <QDockWidget>
#include <QMainWindow>
#include <QTimer>
#include <memory>

#include "link/link.hpp"
#include "link/port_watcher.hpp"
#include "model/station_models.hpp"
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
    ~MainWindow() override;

    void setDialect(ronny_dialect dialect) { dialect_ = dialect; }
    // Opens a serial port (any path, a pseudo-terminal too) and remembers it.
    void openSerial(const QString &path, qint32 baud);
    // Opens the in-process simulated robot in a maze file; false (and the
    // reason on the status line) when there is no simulator or the maze
    // cannot be read.
    bool openSimulation(const QString &mazePath);
    // Starts an autonomous mission of the simulated robot (switch to
    // autonomous, press start), as the no-argument start does.
    void startSimulatedMission();
    // The maze the "Simulated robot" entry of the port list opens.
    void setSimulationMaze(const QString &mazePath) { simulationMaze_ = mazePath; }
    void closeLink();
    // Makes any link the current one (closing the previous) and opens it:
    // the entry point for further kinds of link (a replay, say).
    void attachLink(std::unique_ptr<link::Link> link);
    // Replays a session recording through the same models; false (and the
    // reason on the status line) when the file cannot be replayed. Opens
    // paused at the start.
    bool openReplay(const QString &path);
    // The replay being shown, or nothing.
    link::ReplayLink *replay() const;
    widgets::ReplayControls *replayControls() const { return replayControls_; }
    model::SensorHistory &sensorHistory() { return history_; }
    widgets::SensorPlotPanel *sensorPlotPanel() const { return plotPanel_; }
    model::ProtocolLog &protocolLog() { return protocolLog_; }
    widgets::ProtocolInspector *protocolInspector() const { return inspector_; }
    widgets::SessionList *sessionList() const { return sessionList_; }
    // Where live sessions are recorded; empty (the default) records nothing.
    void setRecordingDirectory(const QString &directory);
    QString recordingDirectory() const { return recordingDirectory_; }
    // The current session's file, once its first bytes were written.
    QString recordingPath() const { return recordingPath_; }

    model::StationModels &models() { return models_; }
    link::Link *link() const { return link_.get(); }
    widgets::TeleopController &teleop() { return *teleop_; }
    widgets::ConnectionBar *connectionBar() const { return connection_; }
    widgets::LinkStatusBar *linkStatusBar() const { return statusBar_; }
    widgets::MapPanel *mapPanel() const { return mapPanel_; }
    widgets::SensorPanel *sensorPanel() const { return sensorPanel_; }
    widgets::TuningPanel *tuningPanel() const { return tuning_; }
    widgets::TeleopPad *teleopPad() const { return teleopPad_; }
    widgets::SimControls *simControls() const { return simControls_; }

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void buildDocks();
    void buildMenus();
    void chooseReplayFile();
    void onOpenRequested(const QString &port, qint32 baud);
    void onLinkState(link::LinkState state, const QString &text);
    void sendFrame(const QByteArray &frame);
    void updateSendingPermission();
    void saveLayout();
    void startRecording(link::Link &link);
    double liveSeconds(int64_t atNs) const;

    StationSettings &settings_;
    ronny_dialect dialect_ = RONNY_DIALECT_STANDARD;
    QString simulationMaze_;
    QString recordingDirectory_;
    QString recordingPath_;
    model::StationModels models_;
    model::SensorHistory history_;
    model::ProtocolLog protocolLog_;
    qint64 linkOpenedAtNs_ = 0; // the live plot's time zero
    std::unique_ptr<link::Link> link_;
    link::PortWatcher portWatcher_;
    QTimer statsTimer_;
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
