#include "widgets/session_list.hpp"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLocale>
#include <QVBoxLayout>
#include <algorithm>
#include <system_error>

#include "recording/reader.hpp"
#include "widgets/replay_controls.hpp"

namespace ronny::widgets {

namespace {
SessionInfo readSession(const QFileInfo &file)
{
    SessionInfo info;
    info.path = file.absoluteFilePath();
    info.sizeBytes = file.size();
    try {
        const auto recording = recording::readRecordingFile(info.path.toStdString());
        if (recording.header) {
            info.started = QDateTime::fromMSecsSinceEpoch(recording.header->startUnixUs / 1000)
                               .toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
        }
        info.durationSeconds = static_cast<double>(recording.durationUs()) / 1e6;
        if (!recording.damage.empty()) {
            info.problem = QString::fromStdString(recording::describe(recording.damage.front()));
        }
    } catch (const std::system_error &error) {
        info.problem = QString::fromLocal8Bit(error.what());
    }
    return info;
}
} // namespace

QList<SessionInfo> listSessions(const QString &directory)
{
    QList<SessionInfo> sessions;
    const QDir dir(directory);
    for (const QFileInfo &file : dir.entryInfoList({QStringLiteral("*.ronnyrec")}, QDir::Files)) {
        sessions << readSession(file);
    }
    // File names are dates and times: the name order is the time order.
    std::sort(sessions.begin(), sessions.end(),
              [](const SessionInfo &a, const SessionInfo &b) { return a.path > b.path; });
    return sessions;
}

SessionList::SessionList(QWidget *parent)
    : QWidget(parent), table_(new QTableWidget(0, 4, this)), replay_(new QPushButton(tr("Replay"), this)),
      delete_(new QPushButton(tr("Delete"), this)), refresh_(new QPushButton(tr("Refresh"), this)),
      message_(new QLabel(this))
{
    table_->setHorizontalHeaderLabels({tr("started"), tr("duration"), tr("size"), tr("file")});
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
    refresh();
}

void SessionList::setCurrentRecording(const QString &path)
{
    current_ = path;
    refresh();
}

void SessionList::refresh()
{
    sessions_ = directory_.isEmpty() ? QList<SessionInfo>() : listSessions(directory_);
    table_->setRowCount(static_cast<int>(sessions_.size()));
    const QLocale locale;
    for (int row = 0; row < sessions_.size(); ++row) {
        const SessionInfo &session = sessions_[row];
        const bool current = QFileInfo(session.path) == QFileInfo(current_);
        const QString started = session.started.isEmpty() ? tr("(unreadable)") : session.started;
        const QStringList cells = {
            current ? tr("%1 (recording)").arg(started) : started,
            ReplayControls::clockText(static_cast<uint64_t>(session.durationSeconds * 1e6)),
            locale.formattedDataSize(session.sizeBytes), QFileInfo(session.path).fileName()};
        for (int column = 0; column < cells.size(); ++column) {
            auto *item = new QTableWidgetItem(cells[column]);
            item->setToolTip(session.problem.isEmpty() ? session.path : session.problem);
            table_->setItem(row, column, item);
        }
    }
    message_->setText(directory_.isEmpty() ? tr("Recording is off.") : tr("Sessions in %1").arg(QDir::toNativeSeparators(directory_)));
}

bool SessionList::deleteSession(const QString &path)
{
    if (!current_.isEmpty() && QFileInfo(path) == QFileInfo(current_)) {
        message_->setText(tr("%1 is being recorded now; close the link to delete it.").arg(QFileInfo(path).fileName()));
        return false;
    }
    if (!QFile::remove(path)) {
        message_->setText(tr("Could not delete %1.").arg(QDir::toNativeSeparators(path)));
        return false;
    }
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
