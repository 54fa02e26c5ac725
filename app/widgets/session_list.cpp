#include "widgets/session_list.hpp"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLocale>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>
#include <memory>
#include <system_error>

#include "recording/session_summary.hpp"
#include "widgets/replay_controls.hpp"

namespace ronny::widgets {

namespace {
// Reads in the background and hands the result to `use` on the GUI thread,
// unless `owner` is gone by then.
template <typename Result, typename Read, typename Use>
void readOffThread(QObject *owner, Read read, Use use)
{
    auto result = std::make_shared<Result>();
    QThread *reader = QThread::create([result, read] { *result = read(); });
    QObject::connect(reader, &QThread::finished, owner, [result, use] { use(std::move(*result)); });
    QObject::connect(reader, &QThread::finished, reader, &QObject::deleteLater);
    reader->start(QThread::LowPriority);
}

QString settingOf(const SessionInfo &info, const char *key)
{
    const auto value = info.header ? info.header->setting(key) : std::nullopt;
    return value ? QString::fromStdString(*value) : QString();
}
} // namespace

QString SessionInfo::linkKind() const { return header ? QString::fromStdString(header->link) : QString(); }

QString SessionInfo::portOrMaze() const
{
    const QString port = settingOf(*this, "port");
    return port.isEmpty() ? settingOf(*this, "maze") : port;
}

SessionInfo readSession(const QString &path)
{
    SessionInfo info;
    info.path = QFileInfo(path).absoluteFilePath();
    const recording::SessionSummary summary = recording::readSessionSummary(info.path.toStdString());
    info.sizeBytes = static_cast<qint64>(summary.fileSize);
    if (summary.header && summary.header->startUnixUs != 0) { // 0: the header's start_time was unreadable
        info.started = QDateTime::fromMSecsSinceEpoch(summary.header->startUnixUs / 1000)
                           .toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
    }
    info.durationSeconds = static_cast<double>(summary.durationUs) / 1e6;
    info.problem = QString::fromStdString(summary.problem);
    info.header = summary.header;
    return info;
}

QList<SessionInfo> listSessions(const QString &directory)
{
    QList<SessionInfo> sessions;
    const QDir dir(directory);
    for (const QFileInfo &file : dir.entryInfoList({QStringLiteral("*.ronnyrec")}, QDir::Files)) {
        sessions << readSession(file.absoluteFilePath());
    }
    // File names are dates and times: the name order is the time order.
    std::sort(sessions.begin(), sessions.end(),
              [](const SessionInfo &a, const SessionInfo &b) { return a.path > b.path; });
    return sessions;
}

SessionList::SessionList(QWidget *parent)
    : QWidget(parent), liveTimer_(this), table_(new QTableWidget(0, ColumnCount, this)),
      replay_(new QPushButton(tr("Replay"), this)), delete_(new QPushButton(tr("Delete"), this)),
      refresh_(new QPushButton(tr("Refresh"), this)), message_(new QLabel(this))
{
    table_->setHorizontalHeaderLabels(
        {tr("started"), tr("length"), tr("size"), tr("link"), tr("port or maze"), tr("damage"), tr("file")});
    table_->setTabKeyNavigation(false); // Tab leaves the table; arrows move in it
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    message_->setWordWrap(true);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(replay_);
    buttons->addWidget(delete_);
    buttons->addStretch(1);
    buttons->addWidget(refresh_);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(table_, 1);
    layout->addLayout(buttons);
    layout->addWidget(message_);

    connect(refresh_, &QPushButton::clicked, this, &SessionList::refresh);
    liveTimer_.setInterval(kLiveIntervalMs);
    connect(&liveTimer_, &QTimer::timeout, this, &SessionList::readCurrent);
    connect(replay_, &QPushButton::clicked, this, [this] {
        if (!selectedPath().isEmpty()) {
            emit replayRequested(selectedPath());
        }
    });
    connect(table_, &QTableWidget::cellDoubleClicked, this, [this] { emit replayRequested(selectedPath()); });
    connect(delete_, &QPushButton::clicked, this, [this] {
        if (!selectedPath().isEmpty()) {
            deleteSession(selectedPath());
        }
    });
}

void SessionList::setDirectory(const QString &directory)
{
    directory_ = directory;
    message_->setText(directory_.isEmpty() ? tr("Recording is off.") : tr("Sessions in %1").arg(QDir::toNativeSeparators(directory_)));
    refresh();
}

void SessionList::setSampleDirectory(const QString &directory)
{
    sampleDirectory_ = directory;
    refresh();
}

void SessionList::setCurrentRecording(const QString &path)
{
    current_ = path;
    if (current_.isEmpty()) {
        liveTimer_.stop();
    } else {
        liveTimer_.start();
    }
    fillTable();
    refresh();
}

void SessionList::refresh()
{
    const quint64 generation = ++generation_;
    const auto read = [directory = directory_, samples = sampleDirectory_] {
        QList<SessionInfo> found = directory.isEmpty() ? QList<SessionInfo>() : listSessions(directory);
        if (!samples.isEmpty()) {
            QList<SessionInfo> bundled = listSessions(samples);
            std::reverse(bundled.begin(), bundled.end()); // by name
            for (SessionInfo &sample : bundled) {
                sample.sample = true;
                found << std::move(sample);
            }
        }
        return found;
    };
    // Dropped when a newer refresh was asked for meanwhile.
    readOffThread<QList<SessionInfo>>(this, read, [this, generation](QList<SessionInfo> found) {
        if (generation == generation_) {
            show(std::move(found));
        }
    });
}

void SessionList::readCurrent()
{
    if (current_.isEmpty() || currentReadPending_) {
        return;
    }
    currentReadPending_ = true;
    readOffThread<SessionInfo>(this, [path = current_] { return readSession(path); }, [this](SessionInfo info) {
        currentReadPending_ = false;
        showCurrent(info);
    });
}

void SessionList::showCurrent(const SessionInfo &info)
{
    if (QFileInfo(info.path) != QFileInfo(current_)) {
        return; // the recording changed meanwhile
    }
    const auto listed = std::find_if(sessions_.begin(), sessions_.end(), [&info](const SessionInfo &session) {
        return QFileInfo(session.path) == QFileInfo(info.path);
    });
    if (listed == sessions_.end()) {
        refresh(); // a new file: list the folder again
        return;
    }
    *listed = info;
    fillTable();
    emit currentRecordingRead();
}

void SessionList::show(QList<SessionInfo> sessions)
{
    sessions_ = std::move(sessions);
    fillTable();
    emit refreshed();
}

void SessionList::fillTable()
{
    table_->setRowCount(static_cast<int>(sessions_.size()));
    const QLocale locale;
    for (int row = 0; row < sessions_.size(); ++row) {
        const SessionInfo &session = sessions_[row];
        const bool current = QFileInfo(session.path) == QFileInfo(current_);
        QString started = session.started.isEmpty() ? tr("(unreadable)") : session.started;
        if (current) {
            started = tr("%1 (recording)").arg(started);
        } else if (session.sample) {
            started = tr("%1 (sample)").arg(started);
        }
        const QString damage = session.problem.isEmpty() ? (session.header ? tr("none") : QString()) : session.problem;
        const QStringList cells = {started,
                                   ReplayControls::clockText(static_cast<uint64_t>(session.durationSeconds * 1e6)),
                                   locale.formattedDataSize(session.sizeBytes),
                                   session.linkKind(),
                                   session.portOrMaze(),
                                   damage,
                                   QFileInfo(session.path).fileName()};
        for (int column = 0; column < cells.size(); ++column) {
            auto *item = new QTableWidgetItem(cells[column]);
            item->setToolTip(session.problem.isEmpty() ? session.path : session.problem);
            table_->setItem(row, column, item);
        }
    }
}

bool SessionList::deleteSession(const QString &path)
{
    const auto listed = std::find_if(sessions_.begin(), sessions_.end(), [&path](const SessionInfo &session) {
        return QFileInfo(session.path) == QFileInfo(path);
    });
    if (listed != sessions_.end() && listed->sample) {
        message_->setText(tr("%1 is a sample that comes with the station; it cannot be deleted.").arg(QFileInfo(path).fileName()));
        return false;
    }
    if (!current_.isEmpty() && QFileInfo(path) == QFileInfo(current_)) {
        message_->setText(tr("%1 is being recorded now; close the link to delete it.").arg(QFileInfo(path).fileName()));
        return false;
    }
    if (!QFile::remove(path)) {
        message_->setText(tr("Could not delete %1.").arg(QDir::toNativeSeparators(path)));
        return false;
    }
    sessions_.removeIf([&path](const SessionInfo &session) { return QFileInfo(session.path) == QFileInfo(path); });
    fillTable();
    refresh();
    message_->setText(tr("Deleted %1.").arg(QFileInfo(path).fileName()));
    return true;
}

QString SessionList::selectedPath() const
{
    const int row = table_->currentRow();
    return row >= 0 && row < sessions_.size() ? sessions_[row].path : QString();
}

} // namespace ronny::widgets
