#include "widgets/note_delegate.hpp"

#include <QKeyEvent>
#include <QPlainTextEdit>
#include <algorithm>

namespace ronny::widgets {

QWidget *NoteDelegate::createEditor(QWidget *parent, const QStyleOptionViewItem &, const QModelIndex &) const
{
    auto *editor = new QPlainTextEdit(parent);
    editor->setTabChangesFocus(true);
    editor->setPlaceholderText(tr("What to remember about this run (Ctrl+Return keeps it, Escape drops the change)"));
    return editor;
}

void NoteDelegate::setEditorData(QWidget *editor, const QModelIndex &index) const
{
    auto *text = static_cast<QPlainTextEdit *>(editor);
    text->setPlainText(index.data(Qt::EditRole).toString());
    text->moveCursor(QTextCursor::End);
}

void NoteDelegate::setModelData(QWidget *editor, QAbstractItemModel *model, const QModelIndex &index) const
{
    model->setData(index, static_cast<QPlainTextEdit *>(editor)->toPlainText(), Qt::EditRole);
}

// Taller and wider than the cell: a note is read as lines, not a sliver.
void NoteDelegate::updateEditorGeometry(QWidget *editor, const QStyleOptionViewItem &option, const QModelIndex &) const
{
    QRect area = option.rect;
    area.setHeight(std::max(area.height(), editor->fontMetrics().lineSpacing() * kEditorLines + 12));
    area.setWidth(std::max(area.width(), editor->fontMetrics().averageCharWidth() * 40));
    if (const QWidget *viewport = editor->parentWidget()) {
        area.moveRight(std::min(area.right(), viewport->width() - 1));
        area.moveLeft(std::max(area.left(), 0));
    }
    editor->setGeometry(area);
}

bool NoteDelegate::eventFilter(QObject *editor, QEvent *event)
{
    if (event->type() == QEvent::KeyPress) {
        const auto *key = static_cast<QKeyEvent *>(event);
        if ((key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter) && (key->modifiers() & Qt::ControlModifier)) {
            auto *widget = static_cast<QWidget *>(editor);
            emit commitData(widget);
            emit closeEditor(widget, QAbstractItemDelegate::NoHint);
            return true;
        }
    }
    return QStyledItemDelegate::eventFilter(editor, event);
}

} // namespace ronny::widgets
