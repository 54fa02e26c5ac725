#include "station/main_window.hpp"

#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QMenuBar>
#include <QMimeData>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QStatusBar>
#include <QVBoxLayout>

#include "link/monotonic_clock.hpp"
#include "link/serial_link.hpp"
#include "link/sim_link.hpp"
#include "link/threaded_link.hpp"
#include "ronny_version.h"
#include "widgets/about_dialog.hpp"

namespace ronny::station {

namespace {
qint64 nowMs()
{
    static QElapsedTimer clock = [] {
        QElapsedTimer timer;
        timer.start();
        return timer;
    }();
    return clock.elapsed();
}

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
    : QMainWindow(parent), settings_(settings), statsTimer_(this),
      teleop_(new widgets::TeleopController(this, this)), connection_(new widgets::ConnectionBar(this)),
      statusBar_(new widgets::LinkStatusBar(models_.stats(), this)),
      mapPanel_(new widgets::MapPanel(models_.map(), this)),
      sensorPanel_(new widgets::SensorPanel(models_.robot(), this)),
      teleopPad_(new widgets::TeleopPad(*teleop_, this)), tuning_(new widgets::TuningPanel(settings.tuning(), this)),
      simControls_(new widgets::SimControls(this)), replayControls_(new widgets::ReplayControls(this)),
      plotPanel_(new widgets::SensorPlotPanel(history_, this)), inspector_(new widgets::ProtocolInspector(protocolLog_, this)),
      sessionList_(new widgets::SessionList(this))
{
    setWindowTitle(tr("Ronny ground station"));
    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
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
    connect(connection_, &widgets::ConnectionBar::closeRequested, this, &MainWindow::closeLink);

    connect(teleop_, &widgets::TeleopController::frameReady, this, &MainWindow::sendFrame);
    connect(tuning_, &widgets::TuningPanel::frameReady, this, &MainWindow::sendFrame);
    connect(tuning_, &widgets::TuningPanel::valuesSent, this,
            [this](const widgets::TuningValues &values) { settings_.setTuning(values); });
    connect(&models_.robot(), &model::RobotState::modeChanged, this, &MainWindow::updateSendingPermission);

    statsTimer_.start(1000);
    connect(&statsTimer_, &QTimer::timeout, this, [this] { models_.stats().sample(nowMs()); });
    models_.stats().sample(nowMs());

    mapPanel_->view()->setFocus();
    restoreGeometry(settings_.windowGeometry());
    restoreState(settings_.windowState());
    updateSendingPermission();
}

MainWindow::~MainWindow()
{
    // The link's signals must not reach half-destroyed widgets.
    if (link_) {
        link_->disconnect(this);
    }
    link_.reset();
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
    connect(sessionList_, &widgets::SessionList::replayRequested, this, &MainWindow::openReplay);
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
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a session recording"), recordingDirectory_,
                                                      tr("Session recordings (*.ronnyrec);;All files (*)"));
    if (!path.isEmpty()) {
        openReplay(path);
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
        openReplay(urls.first().toLocalFile());
    }
}

bool MainWindow::openReplay(const QString &path)
{
    QString error;
    auto timeline = link::ReplayTimeline::load(path, &error);
    if (!timeline) {
        connection_->showState(link::LinkState::Failed, error);
        statusBar()->showMessage(error);
        return false;
    }
    auto link = std::make_unique<link::ReplayLink>(std::move(*timeline), path);
    link::ReplayLink *replay = link.get();
    models_.clear();
    attachLink(std::move(link));
    history_.clear();
    protocolLog_.clear();
    connect(replay, &link::ReplayLink::rewound, this, [this] {
        models_.clear();
        history_.clear();
        protocolLog_.clear();
    });
    connect(replay, &link::ReplayLink::replayingEvents, this, [this, replay](quint64 from, quint64 to) {
        const auto &events = replay->timeline().events();
        std::vector<model::ProtocolLog::Entry> entries;
        for (quint64 i = from; i < to; ++i) {
            const double seconds = static_cast<double>(events[i].timeUs) / 1e6;
            const bool sent = events[i].direction == recording::Direction::Sent;
            if (!sent) {
                history_.add(seconds, events[i].event);
            }
            entries.push_back({seconds, sent, events[i].event});
        }
        protocolLog_.add(std::move(entries));
    });
    replayControls_->attach(replay);
    replayDock_->show();
    return true;
}

link::ReplayLink *MainWindow::replay() const { return qobject_cast<link::ReplayLink *>(link_.get()); }

void MainWindow::attachLink(std::unique_ptr<link::Link> link)
{
    closeLink();
    link_ = std::move(link);
    models_.stats().reset();
    linkOpenedAtNs_ = link::monotonicNs();
    connect(link_.get(), &link::Link::batchReceived, this, [this](const link::DecodedBatch &batch) {
        models_.stats().addBytesIn(batch.bytes);
        models_.apply(batch.events);
        if (!replay()) { // a replay gives the plot each event's recorded time
            const double seconds = liveSeconds(batch.receivedAtNs);
            std::vector<model::ProtocolLog::Entry> entries;
            for (const ronny::Event &event : batch.events) {
                history_.add(seconds, event);
                entries.push_back({seconds, false, event});
            }
            protocolLog_.add(std::move(entries));
        }
    });
    connect(link_.get(), &link::Link::bytesWritten, this,
            [this](qint64 bytes) { models_.stats().addBytesOut(bytes); });
    connect(link_.get(), &link::Link::stateChanged, this, &MainWindow::onLinkState);
    startRecording(*link_);
    link_->open();
    mapPanel_->view()->setFocus();
}

void MainWindow::setRecordingDirectory(const QString &directory)
{
    recordingDirectory_ = directory;
    sessionList_->setDirectory(directory);
}

void MainWindow::startRecording(link::Link &link)
{
    recordingPath_.clear();
    auto *threaded = qobject_cast<link::ThreadedLink *>(&link);
    const link::LinkDescription description = link.description();
    if (recordingDirectory_.isEmpty() || !threaded || description.kind.isEmpty()) {
        return;
    }
    auto recorder = std::make_unique<link::SessionRecorder>(recordingDirectory_, description,
                                                      QStringLiteral(RONNY_VERSION));
    connect(recorder.get(), &link::SessionRecorder::recordingStarted, this, [this](const QString &path) {
        recordingPath_ = path;
        sessionList_->setCurrentRecording(path);
        statusBar()->showMessage(tr("Recording to %1").arg(QDir::toNativeSeparators(path)), 5000);
    });
    connect(recorder.get(), &link::SessionRecorder::recordingFailed, this, [this](const QString &reason) {
        statusBar()->showMessage(tr("Not recording: %1").arg(reason));
    });
    threaded->recordInto(std::move(recorder));
}

void MainWindow::openSerial(const QString &path, qint32 baud)
{
    settings_.setLastPort(path);
    settings_.setLastBaud(baud);
    connection_->setPortText(path);
    connection_->setBaud(baud);
    attachLink(std::make_unique<link::SerialLink>(path, baud, dialect_));
}

bool MainWindow::openSimulation(const QString &mazePath)
{
    simulationMaze_ = mazePath;
    QString error;
    auto link = link::SimLink::create(mazePath, &error);
    if (!link) {
        connection_->showState(link::LinkState::Failed, tr("Could not start the simulated robot: %1").arg(error));
        return false;
    }
    link::SimLink *sim = link.get();
    attachLink(std::move(link));
    connection_->setPortText(widgets::ConnectionBar::simulatorEntry());
    simControls_->setSimulatorActive(true, QFileInfo(mazePath).fileName());
    connect(simControls_, &widgets::SimControls::autonomousSwitchChanged, sim, &link::SimLink::setAutonomousSwitch);
    connect(simControls_, &widgets::SimControls::startPressed, sim, &link::SimLink::pressStartButton);
    connect(simControls_, &widgets::SimControls::resetRequested, sim, &link::SimLink::resetRobot);
    connect(sim, &link::SimLink::missionStateChanged, simControls_, &widgets::SimControls::showMissionState);
    return true;
}

void MainWindow::startSimulatedMission()
{
    simControls_->modeSwitch()->setCurrentIndex(0);
    simControls_->startButton()->click();
}

void MainWindow::closeLink()
{
    teleop_->releaseAll();
    simControls_->setSimulatorActive(false);
    simControls_->disconnect(this);
    replayControls_->attach(nullptr);
    if (replayDock_) {
        replayDock_->hide();
    }
    if (!link_) {
        return;
    }
    simControls_->disconnect(link_.get());
    link_->disconnect(this);
    link_.reset();
    recordingPath_.clear();
    sessionList_->setCurrentRecording(QString()); // the file is complete: list it as such
    onLinkState(link::LinkState::Closed, tr("Not connected."));
}

void MainWindow::onOpenRequested(const QString &port, qint32 baud)
{
    if (port == widgets::ConnectionBar::simulatorEntry()) {
        if (openSimulation(simulationMaze_)) {
            startSimulatedMission();
        }
        return;
    }
    openSerial(port, baud);
}

void MainWindow::onLinkState(link::LinkState state, const QString &text)
{
    connection_->showState(state, text);
    statusBar_->showState(state);
    updateSendingPermission();
}

void MainWindow::updateSendingPermission()
{
    const bool open = link_ && link_->state() == link::LinkState::Open;
    QString reason;
    if (!link_ || !link_->acceptsCommands()) {
        reason = link_ ? tr("this link does not send to a robot.") : tr("not connected to a robot.");
    } else if (!open) {
        reason = tr("the link is not open.");
    } else if (models_.robot().mode() == model::RobotMode::Autonomous) {
        reason = tr("the robot reports autonomous mode; set its switch to manual to drive.");
    }
    teleop_->setBlockedReason(reason);
    tuning_->setSendingEnabled(open && link_->acceptsCommands());
}

double MainWindow::liveSeconds(int64_t atNs) const { return static_cast<double>(atNs - linkOpenedAtNs_) / 1e9; }

void MainWindow::sendFrame(const QByteArray &frame)
{
    if (link_ && link_->state() == link::LinkState::Open && link_->acceptsCommands()) {
        link_->write(frame);
        // The inspector shows what was sent, decoded like what arrives.
        ronny::Decoder decoder(dialect_);
        std::vector<ronny::Event> events;
        decoder.feed(reinterpret_cast<const uint8_t *>(frame.constData()), static_cast<size_t>(frame.size()), events);
        decoder.finish(events);
        std::vector<model::ProtocolLog::Entry> entries;
        for (ronny::Event &event : events) {
            entries.push_back({liveSeconds(link::monotonicNs()), true, std::move(event)});
        }
        protocolLog_.add(std::move(entries));
    }
}

void MainWindow::saveLayout() { settings_.setWindowLayout(saveGeometry(), saveState()); }

void MainWindow::closeEvent(QCloseEvent *event)
{
    saveLayout();
    settings_.sync();
    QMainWindow::closeEvent(event);
}

} // namespace ronny::station
