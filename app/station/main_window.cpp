#include "station/main_window.hpp"

#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QMenuBar>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabBar>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "link/replay_link.hpp"
#include "link/serial_link.hpp"
#include "link/sim_link.hpp"
#include "station/bringup_dialog.hpp"
#include "station/bundled_maze.hpp"
#include "station/port_memory.hpp"
#include "station/gamepad_menu.hpp"
#include "station/language_menu.hpp"
#include "widgets/about_dialog.hpp"
#include "widgets/dock_on_screen.hpp"
#include "widgets/focus_ring.hpp"
#include "widgets/keyboard_help_dialog.hpp"
#include "widgets/link_banner.hpp"
#include "widgets/panel_scroll_area.hpp"
#include "widgets/reading_order.hpp"
#include "widgets/recording_notice.hpp"
#include "widgets/sentence.hpp"
#include "widgets/summary_label.hpp"

namespace ronny::station {

namespace {
// A panel that keeps its own size inside a dock of any size: smaller docks
// scroll instead of pushing the window past a laptop's screen. The pad
// keeps Qt's own resizable area: its dock is sized to the pad's height for
// its width (teleopPadHeight).
QWidget *scrolled(QWidget *content)
{
    auto *area = new QScrollArea;
    area->setWidget(content);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setFocusPolicy(Qt::NoFocus); // its content takes the focus
    return area;
}

QDockWidget *makeDock(QMainWindow *window, const QString &title, const QString &name, QWidget *content)
{
    auto *widget = new QDockWidget(title, window);
    widget->setObjectName(name); // saveState() needs names
    widget->setWidget(content);
    widget->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                        QDockWidget::DockWidgetClosable);
    widgets::keepDockOnScreen(widget);
    return widget;
}

// The width of the docks' driving column: the teleop pad's own width.
constexpr int kDrivingColumnMin = 240;
constexpr int kDrivingColumnMax = 320;
// The history column never gets less than this; the map takes the rest up
// to a square.
constexpr int kHistoryColumnMin = 420;
// One column (below DockColumns::Two's width) is at least this wide: the
// plot's buttons and the tuning fields in a row.
constexpr int kOneColumnMin = 430;
// The most of the driving column's height the whole pad takes: its Stop is
// whole at 1024 x 600 with a font 1.25 times the default (under a window
// manager's title bar too), and the plot below still fits its tab.
constexpr int kPadShare = 55;
// A dock's title bar and frame around its panel.
constexpr int kDockChrome = 36;
// The splitter between docks and between the docks and the map.
constexpr int kDockSeparator = 6;
// The saved layouts of this arrangement (the top panel, no tool bar at the
// top): those of the earlier one are not restored.
constexpr int kLayoutVersion = 2;

// A dock that is part of the window's frame: no title bar, cannot be
// closed, moved or floated.
QDockWidget *makeFixedDock(QMainWindow *window, const QString &title, const QString &name, QWidget *content)
{
    auto *widget = new QDockWidget(title, window);
    widget->setObjectName(name);
    widget->setWidget(content);
    widget->setFeatures(QDockWidget::NoDockWidgetFeatures);
    widget->setTitleBarWidget(new QWidget(widget));
    return widget;
}
} // namespace

MainWindow::MainWindow(StationSettings &settings, QWidget *parent)
    : QMainWindow(parent), settings_(settings), teleop_(new widgets::TeleopController(this, this)),
      gamepad_(new GamepadDriving(*teleop_, this)), gamepadStatus_(new QLabel(this)),
      connection_(new widgets::ConnectionBar(this)),
      statusBar_(new widgets::LinkStatusBar(session_.models().stats(), session_.models().health(), this)),
      mapPanel_(new widgets::MapPanel(session_.models().map(), this)),
      sensorPanel_(new widgets::SensorPanel(session_.models().robot(), this)),
      teleopPad_(new widgets::TeleopPad(*teleop_, this)),
      tuning_(new widgets::TuningPanel(settings.tuning(), this)), simControls_(new widgets::SimControls(this)),
      replayControls_(new widgets::ReplayControls(this)),
      plotPanel_(new widgets::SensorPlotPanel(session_.models().history(), this)),
      inspector_(new widgets::ProtocolInspector(session_.models().log(), this)),
      sessionList_(new widgets::SessionList(this)), missionStrip_(new widgets::MissionStrip(this)),
      eventList_(new widgets::EventTimelineView(this)), banner_(new widgets::BannerArea(this)),
      openFailure_(new widgets::MessageBanner(this)), dialectNotice_(new widgets::DialectNotice(this))
{
    setWindowTitle(tr("Ronny ground station"));
    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(4, 4, 4, 0);
    layout->addWidget(banner_);
    banner_->addBanner(openFailure_);
    banner_->addBanner(new widgets::RecordingNotice(session_, central));
    banner_->addBanner(new widgets::LinkBanner(session_, banner_));
    banner_->addBanner(dialectNotice_);
    layout->addWidget(mapPanel_, 1);
    setCentralWidget(central);
    statusBar()->addPermanentWidget(statusBar_, 1);
    // Which button is the gamepad's dead-man and what it does: shown while
    // a gamepad is connected.
    gamepadStatus_->setObjectName(QStringLiteral("gamepad-status"));
    gamepadStatus_->hide();
    statusBar()->addPermanentWidget(gamepadStatus_);
    // The label itself, not the window, is captured: the gamepad may say
    // something while the window's children are deleted, after the window
    // itself is gone.
    connect(gamepad_, &GamepadDriving::statusChanged, gamepadStatus_, [label = gamepadStatus_](const QString &text) {
        label->setText(text);
        label->setVisible(!text.isEmpty());
    });
    missionReports_ = new MissionReports(session_, this, statusBar());
    buildDocks();
    buildMenus();
    setAcceptDrops(true);
    teleop_->setDriveSurfaces({mapPanel_->view(), teleopPad_});
    // The map's armed border: the keys drive now (armed, and not refused).
    // The view and the controller are captured, not the window: focus moves
    // (and disarms) while the window's children are deleted, after the
    // window itself is gone.
    auto *mapView = mapPanel_->view();
    const auto showArmed = [mapView, teleop = teleop_] { mapView->setDrivingArmed(teleop->isArmed() && !teleop->isBlocked()); };
    connect(teleop_, &widgets::TeleopController::armedChanged, mapView, showArmed);
    connect(teleop_, &widgets::TeleopController::blockedReasonChanged, mapView, showArmed);
    new widgets::FocusRing(this); // the keyboard focus seen on every widget

    new PortMemory(settings_, session_, *connection_, *dialectNotice_, this);
    connection_->setPorts(portWatcher_.ports());
    connection_->setPortText(settings_.lastPort());
    connection_->setBaud(settings_.lastBaud());
    connect(&portWatcher_, &link::PortWatcher::portsChanged, connection_, &widgets::ConnectionBar::setPorts);
    connect(connection_, &widgets::ConnectionBar::openRequested, this, &MainWindow::onOpenRequested);
    connect(connection_, &widgets::ConnectionBar::closeRequested, &session_, &session::Session::close);

    connect(teleop_, &widgets::TeleopController::frameReady, &session_, &session::Session::send);
    connect(teleop_, &widgets::TeleopController::stopRequested, &session_, &session::Session::sendStop);
    connect(tuning_, &widgets::TuningPanel::frameReady, &session_, &session::Session::send);
    connect(tuning_, &widgets::TuningPanel::valuesSent, this,
            [this](const widgets::TuningValues &values) { settings_.setTuning(values); });
    connectSession();
    sensorPanel_->followHealth(session_.models().health());
    sensorPanel_->followPose(session_.models().map());
    mapPanel_->keepMapBox()->setChecked(settings_.keepMapOnNewLink());
    session_.setKeepMapOnNewLink(settings_.keepMapOnNewLink());
    connect(mapPanel_->keepMapBox(), &QCheckBox::toggled, this, [this](bool keep) {
        settings_.setKeepMapOnNewLink(keep);
        session_.setKeepMapOnNewLink(keep);
    });
    mapPanel_->view()->followSession(session_);
    mapPanel_->view()->followSensors(session_.models().robot());
    tuning_->followRobot(session_.models().tuning());
    tuning_->followTestRun(session_.models().testRun());
    // Gain sets are the user's data: beside the sessions, in the data folder.
    tuning_->setGainSetFolder(QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                                  .filePath(QStringLiteral("gain-sets")));
    connect(&session_.models().robot(), &model::RobotState::modeChanged, simControls_,
            &widgets::SimControls::showReportedMode);
    connect(&session_.models().robot(), &model::RobotState::modeChanged, this, &MainWindow::shapeTeleopPad);
    connect(&session_.models().robot(), &model::RobotState::modeChanged, gamepad_, &GamepadDriving::setRobotMode);
    connect(teleopPad_, &widgets::TeleopPad::compactChanged, this, &MainWindow::fitTeleopDock);
    connect(&session_.models().mission(), &model::MissionModel::changed, this, &MainWindow::showMissionStatus);
    connect(&session_.models().mission(), &model::MissionModel::changed, this, &MainWindow::showEvents);
    connect(eventList_, &widgets::EventTimelineView::seekRequested, this, [this](quint64 timeUs) {
        if (link::ReplayLink *replay = session_.replay()) {
            replay->seek(timeUs);
        }
    });
    connect(&session_.models().health(), &model::LinkHealth::healthChanged, this, &MainWindow::showLinkHealth);

    mapPanel_->view()->setFocus();
    restoreLayout();
    updateSendingPermission();
}

QDockWidget *MainWindow::dock(const QString &name) const
{
    for (QDockWidget *candidate : docks_) {
        if (candidate->objectName() == name) {
            return candidate;
        }
    }
    return nullptr;
}

void MainWindow::addStatusField(QWidget *field, int stretch)
{
    statusBar()->insertPermanentWidget(static_cast<int>(statusFields_.size()), field, stretch);
    statusFields_.append(field);
}

void MainWindow::connectSession()
{
    connect(&session_, &session::Session::linkChanged, this, &MainWindow::showLink);
    connect(&session_, &session::Session::stateChanged, this, &MainWindow::onLinkState);
    connect(&session_, &session::Session::sendingPermissionChanged, this, &MainWindow::updateSendingPermission);
    connect(&session_, &session::Session::openFailed, this, &MainWindow::showOpenFailure);
    connect(&session_, &session::Session::recordingDirectoryChanged, sessionList_,
            &widgets::SessionList::setDirectory);
    sessionList_->setSampleDirectory(bundledRecordingFolder(QCoreApplication::applicationDirPath()));
    connect(&session_, &session::Session::recordingStarted, this, [this](const QString &path) {
        sessionList_->setCurrentRecording(path);
        statusBar()->showMessage(tr("Recording to %1").arg(QDir::toNativeSeparators(path)), 5000);
    });
    connect(&session_, &session::Session::recordingFailed, this,
            [this](const QString &reason) { statusBar()->showMessage(tr("Not recording: %1").arg(widgets::firstLineOf(reason)));
            });
}

// The connection bar, the mission strip and, while a replay is open, its
// controls: at the top of the right column, always shown.
QWidget *MainWindow::buildTopPanel()
{
    auto *panel = new QWidget(this);
    replayToolBar_ = new QToolBar(tr("Replay"), panel);
    replayToolBar_->setObjectName(QStringLiteral("replay-toolbar"));
    replayToolBar_->setMovable(false);
    replayToolBar_->addWidget(replayControls_);
    replayToolBar_->hide();
    replayToolBar_->toggleViewAction()->setEnabled(false); // only while a replay is open
    auto *layout = new QVBoxLayout(panel);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(connection_);
    layout->addWidget(missionStrip_);
    layout->addWidget(replayToolBar_);
    return panel;
}

void MainWindow::buildDocks()
{
    QWidget *pad = scrolled(teleopPad_);
    // As low as the strip (a scroll area would keep its own minimum, about
    // three lines): the sensors under it get the rest.
    pad->setMinimumHeight(1);
    QDockWidget *teleop = makeDock(this, tr("Manual driving"), QStringLiteral("teleop"), pad);
    // The panels under the pad share what it leaves, a laptop's column
    // with the whole pad little: each shrinks to its smallest (the drawing,
    // the plot, a table) before it scrolls, and none holds the pad's dock
    // smaller than the pad.
    using widgets::PanelScrollArea;
    QDockWidget *sensors =
        makeDock(this, tr("Sensors"), QStringLiteral("sensors"), new PanelScrollArea(sensorPanel_));
    QDockWidget *tuning = makeDock(this, tr("Tuning"), QStringLiteral("tuning"), new PanelScrollArea(tuning_));
    QDockWidget *simulator =
        makeDock(this, tr("Simulator"), QStringLiteral("simulator"), new PanelScrollArea(simControls_));
    QDockWidget *history =
        makeDock(this, tr("Sensor history"), QStringLiteral("sensor-history"), new PanelScrollArea(plotPanel_));
    QDockWidget *inspector =
        makeDock(this, tr("Inspector"), QStringLiteral("inspector"), new PanelScrollArea(inspector_));
    QDockWidget *sessions =
        makeDock(this, tr("Sessions"), QStringLiteral("sessions"), new PanelScrollArea(sessionList_));
    QDockWidget *events = makeDock(this, tr("Events"), QStringLiteral("events"), eventList_);
    QDockWidget *top = makeFixedDock(this, tr("Robot"), QStringLiteral("top"), buildTopPanel());
    docks_ = {top, teleop, sensors, events, tuning, simulator, history, inspector, sessions};

    // The right area reaches up to the menu and down to the status bar: the
    // map keeps the window's whole height.
    setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    setDockOptions(dockOptions() | QMainWindow::AllowTabbedDocks | QMainWindow::AnimatedDocks);
    arrangedColumns_ = dockColumnsFor(screenSize());
    arrangeDocks(*this, stationDocks(), arrangedColumns_);
    connect(sessionList_, &widgets::SessionList::replayRequested, &session_, &session::Session::openReplay);
    connect(sessionList_, &widgets::SessionList::compareRequested, this, &MainWindow::compareRuns);
}

StationDocks MainWindow::stationDocks() const
{
    StationDocks docks;
    docks.top = dock(QStringLiteral("top"));
    docks.teleop = dock(QStringLiteral("teleop"));
    docks.sensors = dock(QStringLiteral("sensors"));
    docks.history = dock(QStringLiteral("sensor-history"));
    docks.tabs = {dock(QStringLiteral("events")), dock(QStringLiteral("tuning")), dock(QStringLiteral("simulator")), dock(QStringLiteral("inspector")),
                  dock(QStringLiteral("sessions"))};
    return docks;
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *open = file->addAction(tr("&Open recording..."), this, &MainWindow::chooseReplayFile);
    open->setShortcut(QKeySequence::Open);
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu *view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget *each : std::as_const(docks_)) {
        if (each->features() & QDockWidget::DockWidgetClosable) {
            view->addAction(each->toggleViewAction());
        }
    }
    view->addSeparator();
    view->addAction(replayToolBar_->toggleViewAction());
    view->addSeparator();
    view->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);
    view->addSeparator();
    new LanguageMenu(view, settings_, statusBar());

    // The map's own controls, also where its footer is not shown.
    QMenu *map = menuBar()->addMenu(tr("&Map"));
    map->addAction(tr("&Reset map"), mapPanel_->resetButton(), &QPushButton::click);
    QAction *keep = map->addAction(tr("&Keep map on new link"));
    keep->setCheckable(true);
    connect(keep, &QAction::toggled, mapPanel_->keepMapBox(), &QCheckBox::setChecked);
    connect(mapPanel_->keepMapBox(), &QCheckBox::toggled, keep, &QAction::setChecked);

    QMenu *mission = menuBar()->addMenu(tr("M&ission"));
    mission->addAction(tr("Mission &report"), missionReports_, &MissionReports::showReport);

    QMenu *drive = menuBar()->addMenu(tr("&Drive"));
    QAction *stop = drive->addAction(tr("&Stop"), teleop_, &widgets::TeleopController::stop);
    stop->setShortcuts({QKeySequence(Qt::Key_Escape), QKeySequence(Qt::Key_Space)});
    // The controller acts on both keys itself (Space only where it is no
    // widget's own key); the shortcut here is shown, never triggered twice.
    stop->setShortcutContext(Qt::WidgetShortcut);
    new GamepadMenu(drive, gamepad_->gamepads());

    QMenu *robot = menuBar()->addMenu(tr("&Robot"));
    robot->addAction(tr("&Bring-up..."), this, &MainWindow::openBringup);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Keyboard shortcuts"), this, [this] {
        widgets::KeyboardHelpDialog shortcuts(gamepadHelpRows(), this);
        shortcuts.exec();
    });
    help->addAction(tr("&About Ronny Ground Station"), this, [this] {
        widgets::AboutDialog about(this);
        about.exec();
    });
}

void MainWindow::openBringup()
{
    if (!bringup_)
        bringup_ = new BringupDialog(session_, this);
    bringup_->show();
    bringup_->raise();
    bringup_->activateWindow();
}

// Tab follows the eye: the top panel (the connection bar, a replay's
// controls), the map, the driving column top to bottom (the sensors have no
// controls), the history column top to bottom (the plot, then the tabs under
// it). Built once the panels are laid out (reading order needs their
// geometry).
void MainWindow::buildTabOrder()
{
    // The tab bars of tabbed docks come before the docks they switch:
    // Tab to the bar, arrows to choose a dock, Tab into it.
    QList<QWidget *> dockTabs;
    for (QTabBar *bar : findChildren<QTabBar *>(Qt::FindDirectChildrenOnly)) {
        if (bar->isVisible()) {
            dockTabs << bar;
        }
    }
    QList<QWidget *> order;
    for (QWidget *panel : {static_cast<QWidget *>(connection_), static_cast<QWidget *>(replayControls_),
                           static_cast<QWidget *>(mapPanel_), static_cast<QWidget *>(teleopPad_),
                           static_cast<QWidget *>(plotPanel_)}) {
        order << widgets::readingOrder(panel);
    }
    order << dockTabs;
    for (QWidget *panel : {static_cast<QWidget *>(eventList_), static_cast<QWidget *>(tuning_),
                           static_cast<QWidget *>(simControls_),
                           static_cast<QWidget *>(inspector_), static_cast<QWidget *>(sessionList_)}) {
        order << widgets::readingOrder(panel);
    }
    for (qsizetype i = 1; i < order.size(); ++i) {
        setTabOrder(order[i - 1], order[i]);
    }
}

void MainWindow::resetLayout()
{
    arrangeDocks(*this, stationDocks(), dockColumnsFor(size()));
    arrangedColumns_ = dockColumnsFor(size());
    replayToolBar_->setVisible(replayControls_->isAttached());
    defaultSizesPending_ = true;
    applyDefaultSizes();
}

// The map as wide as it is high (it is square) and as high as the window
// allows; the docks the rest of the width. Two columns: driving as wide as
// the pad needs, history the rest; the pad its own height, the sensors the
// rest; the plot over half of its column. One column: the top panel and the
// pad their own heights, the tabs the rest.
void MainWindow::applyDefaultSizes()
{
    const DockColumns columns = dockColumnsFor(size());
    if (columns != arrangedColumns_) {
        arrangeDocks(*this, stationDocks(), columns);
        arrangedColumns_ = columns;
    }
    QDockWidget *top = dock(QStringLiteral("top"));
    QDockWidget *teleop = dock(QStringLiteral("teleop"));
    QDockWidget *sensors = dock(QStringLiteral("sensors"));
    QDockWidget *history = dock(QStringLiteral("sensor-history"));
    QDockWidget *tabs = dock(QStringLiteral("tuning"));
    const QMargins margins = centralWidget()->layout()->contentsMargins();
    const int mapSide = std::max(0, centralWidget()->height() - margins.top() - margins.bottom());
    const int rightWidth = width() - mapSide - margins.left() - margins.right() - kDockSeparator;
    if (columns == DockColumns::One) {
        resizeDocks({top}, {std::max(kOneColumnMin, rightWidth)}, Qt::Horizontal);
    } else {
        const int drivingWidth =
            std::clamp(sensorPanel_->minimumSizeHint().width() + 24, kDrivingColumnMin, kDrivingColumnMax);
        const int historyWidth = std::max(kHistoryColumnMin, rightWidth - drivingWidth - kDockSeparator);
        resizeDocks({teleop, history}, {drivingWidth, historyWidth}, Qt::Horizontal);
    }
    const int areaHeight = top->height() + teleop->height() + sensors->height() + 2 * kDockSeparator;
    const int topHeight = top->minimumSizeHint().height();
    const int padHeight = std::min(teleopPadHeight(), (areaHeight - topHeight) * kPadShare / 100);
    resizeDocks({top, teleop, sensors}, {topHeight, padHeight, std::max(2, areaHeight - topHeight - padHeight)},
                Qt::Vertical);
    if (columns == DockColumns::Two) {
        const int historyHeight = std::max(2, history->height() + tabs->height());
        resizeDocks({history, tabs}, {historyHeight * 60 / 100, historyHeight * 40 / 100}, Qt::Vertical);
    }
    fitTopPanel(); // the panel's and the pad's own heights, now that the widths are known
}

// What the teleop dock needs for the pad at its width: all of it whole, one
// row as a strip.
int MainWindow::teleopPadHeight() const
{
    const QDockWidget *teleop = dock(QStringLiteral("teleop"));
    // The dock's title bar and frame as laid out (before: an estimate).
    const int chrome = teleop->widget()->height() > 0 ? teleop->height() - teleop->widget()->height() : kDockChrome;
    // The strip wraps nothing: no height for width, its own hint.
    const int pad = std::max(teleopPad_->heightForWidth(std::max(kDrivingColumnMin, teleop->width()) - 24),
                             teleopPad_->minimumSizeHint().height());
    return pad + chrome;
}

// The pad is a strip where its buttons can do nothing: while the robot
// reports autonomous mode, in a replay (which drives nothing), with no link
// open; it is whole wherever driving is allowed (manual mode, or a robot
// that has not said yet).
void MainWindow::shapeTeleopPad() { teleopPad_->setCompact(!session_.driveRefusal().isEmpty()); }

// The pad changed between whole and strip: its dock follows, the sensors
// (or the tabs) under it take or give the difference.
void MainWindow::fitTeleopDock()
{
    QDockWidget *teleop = dock(QStringLiteral("teleop"));
    QDockWidget *below = dock(QStringLiteral("sensors"));
    if (teleop->isFloating() || below->isFloating() || !teleop->isVisible()) {
        return;
    }
    const int both = teleop->height() + below->height();
    const int pad = std::min(teleopPadHeight(), both * kPadShare / 100);
    resizeDocks({teleop, below}, {pad, std::max(2, both - pad)}, Qt::Vertical);
}

// The top panel as high as its content (a replay's controls come and go);
// the pad keeps its height, the docks under it take or give the rest.
void MainWindow::fitTopPanel()
{
    QDockWidget *top = dock(QStringLiteral("top"));
    if (!top->isVisible()) {
        return;
    }
    // No higher than its content at its width (the strip flows into more
    // rows when narrow): what the dock area has beyond goes to the docks
    // below, never into gaps between the panel's rows.
    QWidget *panel = top->widget();
    const int needed = panel->hasHeightForWidth() ? panel->heightForWidth(panel->width())
                                                  : panel->minimumSizeHint().height();
    panel->setMaximumHeight(std::max(needed, panel->minimumSizeHint().height()));
    resizeDocks({top}, {panel->maximumHeight()}, Qt::Vertical);
    fitTeleopDock();
}

QSize MainWindow::screenSize() const
{
    const QScreen *current = screen() ? screen() : QGuiApplication::primaryScreen();
    return current ? current->availableGeometry().size() : QSize();
}

// The layout saved for this screen size, or the default one sized for the
// window once it is shown.
void MainWindow::restoreLayout()
{
    const QSize size = screenSize();
    layoutRestored_ =
        restoreGeometry(settings_.windowGeometry(size)) && restoreState(settings_.windowState(size), kLayoutVersion);
    if (!layoutRestored_) {
        arrangeDocks(*this, stationDocks(), dockColumnsFor(size));
        arrangedColumns_ = dockColumnsFor(size);
        // A laptop's screen is used whole; a big one leaves room around.
        resize(size.width() > 1920 ? size * 9 / 10 : size);
        defaultSizesPending_ = true;
    }
    replayToolBar_->hide(); // no replay open yet
}

// While the layout is the default one of this run (nothing saved was
// restored), its dock sizes follow the window: the window manager's
// maximising comes after the first show.
void MainWindow::resizeEvent(QResizeEvent *event)
{
    QMainWindow::resizeEvent(event);
    if (defaultSizesPending_ && isVisible()) {
        applyDefaultSizes();
    }
    if (isVisible()) {
        QTimer::singleShot(0, this, &MainWindow::fitTopPanel); // the strip's rows follow the width
    }
}

void MainWindow::showForScreen()
{
    if (!layoutRestored_ && screenSize().width() <= 1920) {
        showMaximized();
    } else {
        show();
    }
}

void MainWindow::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    if (!tabOrderBuilt_) {
        tabOrderBuilt_ = true;
        QTimer::singleShot(0, this, &MainWindow::buildTabOrder); // once laid out
    }
    if (defaultSizesPending_) {
        applyDefaultSizes();
    }
    // The top panel and the pad's dock once they are laid out: the default
    // sizes knew only estimates.
    QTimer::singleShot(0, this, &MainWindow::fitTopPanel);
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
    teleop_->interrupt();
    simControls_->setSimulatorActive(false);
    tuning_->setReplay(qobject_cast<link::ReplayLink *>(current) != nullptr);
    replayControls_->attach(nullptr);
    replayToolBar_->hide();
    replayToolBar_->toggleViewAction()->setEnabled(false);
    connection_->setSecondRowShown(!qobject_cast<link::ReplayLink *>(current));
    shapeTeleopPad();
    showLinkHealth();
    showMissionStatus();
    eventList_->clearEvents();
    eventList_->setSeekable(false);
    eventList_->setNow(std::nullopt);
    showEvents();
    QTimer::singleShot(0, this, &MainWindow::fitTopPanel); // once the panel's layout knows
    if (!current) {
        sessionList_->setCurrentRecording(QString()); // the file is complete: list it as such
        // The Robot field said what was replayed: that is no port to open.
        if (!replayShown_.isEmpty() && connection_->portText() == replayShown_.trimmed()) {
            connection_->setPortText(settings_.lastPort());
        }
        replayShown_.clear();
        return;
    }
    if (auto *serial = qobject_cast<link::SerialLink *>(current)) {
        connection_->setPortText(serial->portPath());
        connection_->setBaud(serial->baud());
        connection_->setDialect(serial->dialect()); // what this link speaks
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
        replayShown_ = replay->whatIsReplayed();
        connection_->setPortText(replayShown_);
        replayControls_->attach(replay);
        showReplayEvents(replay);
        replayToolBar_->toggleViewAction()->setEnabled(true);
        replayToolBar_->show();
    }
    mapPanel_->view()->setFocus();
}

void MainWindow::startSimulatedMission()
{
    simControls_->modeSwitch()->setCurrentIndex(0);
    simControls_->startButton()->click();
}

void MainWindow::useDialect(ronny_dialect dialect)
{
    connection_->setDialect(dialect);
    session_.setDialect(dialect);
}

void MainWindow::onOpenRequested(const QString &port, qint32 baud)
{
    if (port == widgets::ConnectionBar::simulatorEntry()) {
        if (session_.openSimulation(session_.simulationMaze())) {
            startSimulatedMission();
        }
        return;
    }
    session_.setDialect(connection_->dialect());
    session_.openSerial(port, baud);
}

void MainWindow::onLinkState(link::LinkState state, const QString &text)
{
    if (state == link::LinkState::Failed) {
        showOpenFailure(text);
        return;
    }
    if (state == link::LinkState::Open) {
        openFailure_->hide();
    }
    connection_->showState(state, text);
    statusBar_->showState(state);
}

void MainWindow::showOpenFailure(const QString &reason)
{
    // What failed and what to do first, where the banner shows it; the
    // rest (a maze's list of problems) behind its Details button.
    const QString whole = reason.trimmed();
    const qsizetype firstLineEnd = whole.indexOf(QLatin1Char('\n'));
    const QString rest = firstLineEnd < 0 ? QString() : QLatin1Char('\n') + whole.mid(firstLineEnd + 1);
    openFailure_->showMessage(tr("%1 Choose another port, maze or recording (File > Open recording...).")
                                  .arg(widgets::asSentence(whole.left(firstLineEnd < 0 ? whole.size() : firstLineEnd))) +
                              rest);
    connection_->showState(link::LinkState::Failed, reason);
    statusBar_->showState(link::LinkState::Failed);
    statusBar()->showMessage(widgets::firstLineOf(reason));
}

void MainWindow::updateSendingPermission()
{
    teleop_->setBlockedReason(session_.driveRefusal());
    tuning_->setSendingEnabled(session_.canSend());
    shapeTeleopPad();
}

void MainWindow::compareRuns(const QStringList &paths)
{
    if (!runOverlay_) {
        runOverlay_ = new widgets::RunOverlay(this);
    }
    runOverlay_->showRuns(paths);
    runOverlay_->show();
    runOverlay_->raise();
}

// A replay's strip follows its clock: the model's status is as of the
// latest event played.
void MainWindow::showMissionStatus() { missionStrip_->showStatus(session_.models().mission().status()); }

// Live: the session's own timeline as it grows (a burst raises the count
// of an event already listed). A replay lists its whole recording instead
// (showReplayEvents).
void MainWindow::showEvents()
{
    if (!session_.replay()) {
        eventList_->showTimeline(session_.models().mission().timeline());
    }
}

// The recording's timeline from the replay's scan, the same events as the
// seek bar's marks; the events still to come are faint.
void MainWindow::showReplayEvents(link::ReplayLink *replay)
{
    eventList_->clearEvents();
    eventList_->setSeekable(true);
    const auto listAll = [this, replay] {
        eventList_->showTimeline(replay->timeline().events());
        eventList_->setNow(replay->positionUs());
    };
    if (replay->isScanned()) {
        listAll();
    } else {
        connect(replay, &link::ReplayLink::scanned, eventList_, listAll);
    }
    connect(replay, &link::ReplayLink::positionChanged, eventList_,
            [this](quint64 timeUs) { eventList_->setNow(timeUs); });
}

void MainWindow::showLinkHealth()
{
    missionStrip_->showLink(session_.models().health().health(), session_.replay() != nullptr);
}

void MainWindow::saveLayout()
{
    settings_.setWindowLayout(screenSize(), saveGeometry(), saveState(kLayoutVersion));
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    teleop_->interrupt(); // nothing may drive a closed window's robot
    saveLayout();
    settings_.sync();
    QMainWindow::closeEvent(event);
}

} // namespace ronny::station
