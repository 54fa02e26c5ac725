#include "station/main_window.hpp"

#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMimeData>
#include <QStatusBar>
#include <QVBoxLayout>

#include "link/replay_link.hpp"
#include "link/serial_link.hpp"
#include "link/sim_link.hpp"
#include "widgets/about_dialog.hpp"
#include "widgets/link_banner.hpp"

namespace ronny::station {

namespace {
QDockWidget *dock(QMainWindow *window, const QString &title, const QString &name, QWidget *content)
{
    auto *widget = new QDockWidget(title, window);
    widget->setObjectName(name); // saveState() needs names
    widget->setWidget(content);
    widget->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    return widget;
}
} // namespace

MainWindow::MainWindow(StationSettings &settings, QWidget *parent)
    : QMainWindow(parent), settings_(settings), teleop_(new widgets::TeleopController(this, this)),
      connection_(new widgets::ConnectionBar(this)),
      statusBar_(new widgets::LinkStatusBar(session_.models().stats(), session_.models().health(), this)),
      mapPanel_(new widgets::MapPanel(session_.models().map(), this)),
      sensorPanel_(new widgets::SensorPanel(session_.models().robot(), this)),
      teleopPad_(new widgets::TeleopPad(*teleop_, this)),
      tuning_(new widgets::TuningPanel(settings.tuning(), this)), simControls_(new widgets::SimControls(this)),
      replayControls_(new widgets::ReplayControls(this)),
      plotPanel_(new widgets::SensorPlotPanel(session_.models().history(), this)),
      inspector_(new widgets::ProtocolInspector(session_.models().log(), this)),
      sessionList_(new widgets::SessionList(this))
{
    setWindowTitle(tr("Ronny ground station"));
    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->addWidget(new widgets::LinkBanner(session_, central));
    layout->addWidget(connection_);
    layout->addWidget(mapPanel_, 1);
    setCentralWidget(central);
    statusBar()->addPermanentWidget(statusBar_, 1);
    buildDocks();
    buildMenus();
    setAcceptDrops(true);

    connection_->setPorts(portWatcher_.ports());
    connection_->setPortText(settings_.lastPort());
    connection_->setBaud(settings_.lastBaud());
    connect(&portWatcher_, &link::PortWatcher::portsChanged, connection_, &widgets::ConnectionBar::setPorts);
    connect(connection_, &widgets::ConnectionBar::openRequested, this, &MainWindow::onOpenRequested);
    connect(connection_, &widgets::ConnectionBar::closeRequested, &session_, &link::Session::close);

    connect(teleop_, &widgets::TeleopController::frameReady, &session_, &link::Session::send);
    connect(tuning_, &widgets::TuningPanel::frameReady, &session_, &link::Session::send);
    connect(tuning_, &widgets::TuningPanel::valuesSent, this,
            [this](const widgets::TuningValues &values) { settings_.setTuning(values); });
    connectSession();
    sensorPanel_->followHealth(session_.models().health());
    mapPanel_->keepMapBox()->setChecked(settings_.keepMapOnNewLink());
    session_.setKeepMapOnNewLink(settings_.keepMapOnNewLink());
    connect(mapPanel_->keepMapBox(), &QCheckBox::toggled, this, [this](bool keep) {
        settings_.setKeepMapOnNewLink(keep);
        session_.setKeepMapOnNewLink(keep);
    });
    mapPanel_->view()->followHealth(session_.models().health());
    tuning_->followRobot(session_.models().tuning());

    mapPanel_->view()->setFocus();
    restoreGeometry(settings_.windowGeometry());
    restoreState(settings_.windowState());
    updateSendingPermission();
}

void MainWindow::connectSession()
{
    connect(&session_, &link::Session::linkChanged, this, &MainWindow::showLink);
    connect(&session_, &link::Session::stateChanged, this, &MainWindow::onLinkState);
    connect(&session_, &link::Session::sendingPermissionChanged, this, &MainWindow::updateSendingPermission);
    connect(&session_, &link::Session::openFailed, this, &MainWindow::showOpenFailure);
    connect(&session_, &link::Session::recordingDirectoryChanged, sessionList_,
            &widgets::SessionList::setDirectory);
    connect(&session_, &link::Session::recordingStarted, this, [this](const QString &path) {
        sessionList_->setCurrentRecording(path);
        statusBar()->showMessage(tr("Recording to %1").arg(QDir::toNativeSeparators(path)), 5000);
    });
    connect(&session_, &link::Session::recordingFailed, this,
            [this](const QString &reason) { statusBar()->showMessage(tr("Not recording: %1").arg(reason)); });
}

void MainWindow::buildDocks()
{
    addDockWidget(Qt::RightDockWidgetArea, dock(this, tr("Sensors"), QStringLiteral("sensors"), sensorPanel_));
    addDockWidget(Qt::RightDockWidgetArea, dock(this, tr("Manual driving"), QStringLiteral("teleop"), teleopPad_));
    addDockWidget(Qt::BottomDockWidgetArea, dock(this, tr("Tuning"), QStringLiteral("tuning"), tuning_));
    addDockWidget(Qt::BottomDockWidgetArea,
                  dock(this, tr("Simulated robot"), QStringLiteral("simulator"), simControls_));
    addDockWidget(Qt::BottomDockWidgetArea,
                  dock(this, tr("Sensor history"), QStringLiteral("sensor-history"), plotPanel_));
    QDockWidget *inspectorDock = dock(this, tr("Protocol inspector"), QStringLiteral("inspector"), inspector_);
    QDockWidget *sessionsDock = dock(this, tr("Sessions"), QStringLiteral("sessions"), sessionList_);
    addDockWidget(Qt::RightDockWidgetArea, inspectorDock);
    addDockWidget(Qt::RightDockWidgetArea, sessionsDock);
    tabifyDockWidget(inspectorDock, sessionsDock);
    inspectorDock->raise();
    connect(sessionList_, &widgets::SessionList::replayRequested, &session_, &link::Session::openReplay);
    replayDock_ = dock(this, tr("Replay"), QStringLiteral("replay"), replayControls_);
    addDockWidget(Qt::BottomDockWidgetArea, replayDock_);
    replayDock_->hide();
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *open = file->addAction(tr("&Open recording..."), this, &MainWindow::chooseReplayFile);
    open->setShortcut(QKeySequence::Open);
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Ronny Ground Station"), this, [this] {
        widgets::AboutDialog about(this);
        about.exec();
    });
}

void MainWindow::chooseReplayFile()
{
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open a session recording"), session_.recordingDirectory(),
                                     tr("Session recordings (*.ronnyrec);;All files (*)"));
    if (!path.isEmpty()) {
        session_.openReplay(path);
    }
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.first().isLocalFile()) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.first().isLocalFile()) {
        event->acceptProposedAction();
        session_.openReplay(urls.first().toLocalFile());
    }
}

void MainWindow::showLink(link::Link *current)
{
    teleop_->releaseAll();
    simControls_->setSimulatorActive(false);
    replayControls_->attach(nullptr);
    replayDock_->hide();
    if (!current) {
        sessionList_->setCurrentRecording(QString()); // the file is complete: list it as such
        return;
    }
    if (auto *serial = qobject_cast<link::SerialLink *>(current)) {
        settings_.setLastPort(serial->portPath());
        settings_.setLastBaud(serial->baud());
        connection_->setPortText(serial->portPath());
        connection_->setBaud(serial->baud());
    }
    if (auto *sim = qobject_cast<link::SimLink *>(current)) {
        connection_->setPortText(widgets::ConnectionBar::simulatorEntry());
        simControls_->setSimulatorActive(true, sim->mazeName());
        connect(simControls_, &widgets::SimControls::autonomousSwitchChanged, sim, &link::SimLink::setAutonomousSwitch);
        connect(simControls_, &widgets::SimControls::startPressed, sim, &link::SimLink::pressStartButton);
        connect(simControls_, &widgets::SimControls::resetRequested, sim, &link::SimLink::resetRobot);
        connect(sim, &link::SimLink::missionStateChanged, simControls_, &widgets::SimControls::showMissionState);
    }
    if (auto *replay = qobject_cast<link::ReplayLink *>(current)) {
        replayControls_->attach(replay);
        replayDock_->show();
    }
    mapPanel_->view()->setFocus();
}

void MainWindow::startSimulatedMission()
{
    simControls_->modeSwitch()->setCurrentIndex(0);
    simControls_->startButton()->click();
}

void MainWindow::onOpenRequested(const QString &port, qint32 baud)
{
    if (port == widgets::ConnectionBar::simulatorEntry()) {
        if (session_.openSimulation(session_.simulationMaze())) {
            startSimulatedMission();
        }
        return;
    }
    session_.openSerial(port, baud);
}

void MainWindow::onLinkState(link::LinkState state, const QString &text)
{
    connection_->showState(state, text);
    statusBar_->showState(state);
}

void MainWindow::showOpenFailure(const QString &reason)
{
    connection_->showState(link::LinkState::Failed, reason);
    statusBar()->showMessage(reason);
}

void MainWindow::updateSendingPermission()
{
    teleop_->setBlockedReason(session_.driveRefusal());
    tuning_->setSendingEnabled(session_.canSend());
}

void MainWindow::saveLayout() { settings_.setWindowLayout(saveGeometry(), saveState()); }

void MainWindow::closeEvent(QCloseEvent *event)
{
    saveLayout();
    settings_.sync();
    QMainWindow::closeEvent(event);
}

} // namespace ronny::station
