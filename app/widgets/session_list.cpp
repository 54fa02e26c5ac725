#include "widgets/session_list.hpp"

#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeySequence>
#include <QLocale>
#include <QShortcut>
#include <QVBoxLayout>
#include <algorithm>

#include "widgets/fitted_columns.hpp"
#include "widgets/note_delegate.hpp"
#include "widgets/off_thread.hpp"
#include "widgets/replay_controls.hpp"
#include "widgets/session_note.hpp"

namespace ronny::widgets {

namespace {
// The characters each column keeps however narrow the list gets.
const QVector<int> kMinimumChars = {10, 6, 5, 5, 6, 6, 5, 5}; // the start: its date whole

QString fileNameOf(const QString &path) { return QFileInfo(path).fileName(); }
} // namespace

SessionList::SessionList(QWidget *parent)
    : QWidget(parent), liveTimer_(this), model_(new SessionTableModel(this)), results_(this), table_(new QTableView(this)),
      columns_(nullptr), replay_(new QPushButton(tr("Replay"), this)),
      compare_(new QPushButton(tr("Compare runs"), this)), delete_(new QPushButton(tr("Delete"), this)),
      undoButton_(new QPushButton(tr("Undo delete"), this)), refresh_(new QPushButton(tr("Refresh"), this)),
      message_(new QLabel(this))
{
    table_->setModel(model_);
    table_->setItemDelegateForColumn(SessionTableModel::Note, new NoteDelegate(table_));
    table_->setTabKeyNavigation(false); // Tab leaves the table; arrows move in it
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    table_->verticalHeader()->hide();
    columns_ = new FittedColumns(table_, kMinimumChars, SessionTableModel::Note);
    compare_->setToolTip(tr("Select two or more sessions (Ctrl+click) to see their runs side by side"));
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    buildLayout();
    connectControls();
    updateButtons();
}

void SessionList::buildLayout()
{
    // Two rows, what opens a session over what deletes one: the five
    // buttons in one row made the dock wider than a laptop's column with a
    // larger font (1.25x: 496 px), which took the room from the map.
    auto *opening = new QHBoxLayout;
    opening->addWidget(replay_);
    opening->addWidget(compare_);
    opening->addStretch(1);
    opening->addWidget(refresh_);
    auto *deleting = new QHBoxLayout;
    deleting->addWidget(delete_);
    deleting->addWidget(undoButton_);
    deleting->addStretch(1);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(table_, 1);
    layout->addLayout(opening);
    layout->addLayout(deleting);
    layout->addWidget(message_);
}

void SessionList::connectControls()
{
    connect(refresh_, &QPushButton::clicked, this, &SessionList::refresh);
    liveTimer_.setInterval(kLiveIntervalMs);
    connect(&liveTimer_, &QTimer::timeout, this, &SessionList::readCurrent);
    connect(replay_, &QPushButton::clicked, this, [this] {
        const QStringList paths = selectedPaths();
        if (paths.size() == 1) {
            emit replayRequested(paths.front());
        }
    });
    // A double-click on the note edits it; anywhere else it replays.
    connect(table_, &QTableView::doubleClicked, this, [this](const QModelIndex &index) {
        if (index.column() != SessionTableModel::Note) {
            emit replayRequested(index.data(SessionTableModel::PathRole).toString());
        }
    });
    connect(compare_, &QPushButton::clicked, this, [this] {
        if (selectedPaths().size() >= 2) {
            emit compareRequested(selectedPaths());
        }
    });
    connect(delete_, &QPushButton::clicked, this, &SessionList::deleteSelected);
    connect(undoButton_, &QPushButton::clicked, this, &SessionList::undoDelete);
    auto *deleteKey = new QShortcut(QKeySequence::Delete, table_, nullptr, nullptr, Qt::WidgetShortcut);
    connect(deleteKey, &QShortcut::activated, this, &SessionList::deleteSelected);
    auto *undoKey = new QShortcut(QKeySequence::Undo, this, nullptr, nullptr, Qt::WidgetWithChildrenShortcut);
    connect(undoKey, &QShortcut::activated, this, &SessionList::undoDelete);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &SessionList::updateButtons);
    connect(model_, &SessionTableModel::noteEdited, this, &SessionList::storeNote);
    connect(&results_, &SessionResults::resultReady, this, [this](const QString &path, const SessionResult &result) {
        model_->setResult(path, result.text(), result.explanation());
    });
}

void SessionList::updateButtons()
{
    const qsizetype selected = selectedPaths().size();
    replay_->setEnabled(selected == 1);
    compare_->setEnabled(selected >= 2);
    delete_->setEnabled(selected >= 1);
    undoButton_->setEnabled(!undo_.empty());
    undoButton_->setToolTip(undo_.empty() ? tr("Nothing deleted in this window yet")
                                          : tr("Put %1 back from the trash").arg(fileNameOf(undo_.back().front().recording())));
}

void SessionList::setDirectory(const QString &directory)
{
    directory_ = directory;
    message_->setText(directory_.isEmpty() ? tr("Recording is off.")
                                           : tr("Sessions in %1").arg(QDir::toNativeSeparators(directory_)));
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
    model_->setCurrentRecording(path);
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
            showSessions(std::move(found));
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
    if (!model_->updateSession(info)) {
        refresh(); // a new file: list the folder again
        return;
    }
    emit currentRecordingRead();
}

void SessionList::showSessions(QList<SessionInfo> sessions)
{
    model_->setSessions(sessions);
    results_.clearQueue();
    for (const SessionInfo &session : std::as_const(sessions)) {
        if (!model_->isCurrent(session.path)) {
            results_.request(session.path);
        }
    }
    if (!selectWhenListed_.isEmpty()) {
        selectPaths(selectWhenListed_);
        selectWhenListed_.clear();
    }
    updateButtons();
    emit refreshed();
}

QStringList SessionList::selectedPaths() const
{
    QList<QModelIndex> rows = table_->selectionModel()->selectedRows();
    std::sort(rows.begin(), rows.end(), [](const QModelIndex &a, const QModelIndex &b) { return a.row() < b.row(); });
    QStringList paths;
    for (const QModelIndex &row : rows) {
        paths << row.data(SessionTableModel::PathRole).toString();
    }
    return paths;
}

void SessionList::selectPaths(const QStringList &paths)
{
    QItemSelection selection;
    for (const QString &path : paths) {
        const int row = model_->rowOf(QFileInfo(path).absoluteFilePath());
        if (row >= 0) {
            selection.select(model_->index(row, 0), model_->index(row, SessionTableModel::ColumnCount - 1));
        }
    }
    QItemSelectionModel *selectionModel = table_->selectionModel();
    selectionModel->select(selection, QItemSelectionModel::ClearAndSelect);
    if (!selection.isEmpty()) {
        selectionModel->setCurrentIndex(selection.indexes().front(), QItemSelectionModel::NoUpdate);
    }
}

void SessionList::storeNote(const QString &path, const QString &note)
{
    const QString problem = writeNote(path, note);
    if (!problem.isEmpty()) {
        message_->setText(tr("Note not kept: %1").arg(problem));
        return;
    }
    const int row = model_->rowOf(path);
    if (const SessionInfo *listed = model_->sessionAt(row)) {
        SessionInfo updated = *listed;
        updated.note = note;
        model_->updateSession(updated);
    }
    message_->setText(note.isEmpty() ? tr("Note of %1 removed.").arg(fileNameOf(path))
                                     : tr("Note kept beside %1.").arg(fileNameOf(path)));
}

QString SessionList::deletionRefusal(const QStringList &paths) const
{
    for (const QString &path : paths) {
        const SessionInfo *listed = model_->sessionAt(model_->rowOf(path));
        if (listed && listed->sample) {
            return tr("%1 is a sample that comes with the station; it cannot be deleted.").arg(fileNameOf(path));
        }
        if (model_->isCurrent(path)) {
            return tr("%1 is being recorded now; close the link to delete it.").arg(fileNameOf(path));
        }
        if (!listed) {
            return tr("%1 is not listed here.").arg(QDir::toNativeSeparators(path));
        }
    }
    return {};
}

void SessionList::deleteSelected()
{
    const QStringList paths = selectedPaths();
    if (paths.isEmpty() || confirmation_) {
        return;
    }
    const QString refusal = deletionRefusal(paths);
    if (!refusal.isEmpty()) {
        message_->setText(paths.size() > 1 ? tr("%1 Nothing deleted.").arg(refusal) : refusal);
        return;
    }
    trash(paths);
}

bool SessionList::deleteSession(const QString &path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const QString refusal = deletionRefusal({absolute});
    if (!refusal.isEmpty()) {
        message_->setText(refusal);
        return false;
    }
    trash({absolute});
    return !QFileInfo::exists(absolute);
}

// To the trash, one after another; those that cannot go there (no trash
// for the folder) wait for the user's word to go for good.
void SessionList::trash(const QStringList &paths)
{
    QList<TrashedRecording> trashed;
    QStringList problems;
    QStringList noTrash;
    for (const QString &path : paths) {
        QString problem;
        if (auto moved = moveRecordingToTrash(path, &problem)) {
            trashed << *moved;
            if (!problem.isEmpty()) {
                problems << problem; // a side file stayed
            }
        } else {
            noTrash << path;
        }
    }
    if (!trashed.isEmpty()) {
        undo_.push_back(trashed);
        QStringList names;
        for (const TrashedRecording &each : std::as_const(trashed)) {
            names << fileNameOf(each.recording());
        }
        message_->setText((tr("Moved %1 to the trash (Undo puts it back).").arg(names.join(QStringLiteral(", "))) +
                           QLatin1Char(' ') + problems.join(QLatin1Char(' ')))
                              .trimmed());
        refresh();
    }
    updateButtons();
    if (!noTrash.isEmpty()) {
        askToDeleteForGood(noTrash);
    }
}

QString SessionList::describeForConfirmation(const QString &path) const
{
    const SessionInfo *listed = model_->sessionAt(model_->rowOf(path));
    if (!listed || !listed->header) {
        return tr("%1 (not a recording, %2)").arg(fileNameOf(path), QLocale().formattedDataSize(listed ? listed->sizeBytes : 0));
    }
    return tr("%1, recorded %2, %3 long (%4)")
        .arg(fileNameOf(path), listed->started,
             ReplayControls::clockText(static_cast<uint64_t>(listed->durationSeconds * 1e6)),
             QLocale().formattedDataSize(listed->sizeBytes));
}

void SessionList::askToDeleteForGood(const QStringList &paths)
{
    QStringList lines;
    for (const QString &path : paths) {
        lines << describeForConfirmation(path);
    }
    auto *box = new QMessageBox(QMessageBox::Warning, tr("Delete for good?"),
                                tr("There is no trash for the session folder on this system, so deleting cannot be "
                                   "undone. Delete for good:\n\n%1").arg(lines.join(QLatin1Char('\n'))),
                                QMessageBox::NoButton, this);
    QPushButton *confirm = box->addButton(tr("Delete for good"), QMessageBox::DestructiveRole);
    box->addButton(QMessageBox::Cancel)->setText(tr("Cancel")); // Qt's own translations may be missing
    box->setDefaultButton(QMessageBox::Cancel);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(box, &QMessageBox::finished, this, [this, box, confirm, paths] {
        if (box->clickedButton() == confirm) {
            deleteForGood(paths);
        } else {
            message_->setText(tr("Nothing deleted."));
        }
    });
    confirmation_ = box;
    box->open();
}

void SessionList::deleteForGood(const QStringList &paths)
{
    // The answer came later: the rules are checked again.
    const QString refusal = deletionRefusal(paths);
    if (!refusal.isEmpty()) {
        message_->setText(tr("%1 Nothing deleted.").arg(refusal));
        return;
    }
    QStringList problems;
    QStringList deleted;
    for (const QString &path : paths) {
        const QString problem = removeRecordingForGood(path);
        if (problem.isEmpty()) {
            deleted << fileNameOf(path);
        } else {
            problems << problem;
        }
    }
    message_->setText((deleted.isEmpty() ? QString() : tr("Deleted %1 for good.").arg(deleted.join(QStringLiteral(", ")))) +
                      QLatin1Char(' ') + problems.join(QLatin1Char(' ')));
    refresh();
}

bool SessionList::undoDelete()
{
    if (undo_.empty()) {
        return false;
    }
    const QList<TrashedRecording> last = undo_.back();
    undo_.pop_back();
    QStringList problems;
    QStringList restored;
    for (const TrashedRecording &trashed : last) {
        const QString problem = restoreFromTrash(trashed);
        if (problem.isEmpty()) {
            restored << trashed.recording();
        } else {
            problems << problem;
        }
    }
    QStringList names;
    for (const QString &path : std::as_const(restored)) {
        names << fileNameOf(path);
    }
    message_->setText((names.isEmpty() ? QString() : tr("Put %1 back.").arg(names.join(QStringLiteral(", ")))) +
                      QLatin1Char(' ') + problems.join(QLatin1Char(' ')));
    updateButtons();
    selectWhenListed_ = restored; // once the folder is read again
    refresh();
    return problems.isEmpty();
}

} // namespace ronny::widgets
