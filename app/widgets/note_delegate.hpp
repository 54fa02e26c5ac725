// Editing a session's note in the list: a text editor of several lines
// opens over the note's cell (Return starts a new line, Ctrl+Return or
// leaving the editor keeps the note, Escape drops the change).
#ifndef RONNY_WIDGETS_NOTE_DELEGATE_HPP
#define RONNY_WIDGETS_NOTE_DELEGATE_HPP

#include <QStyledItemDelegate>

namespace ronny::widgets {

class NoteDelegate : public QStyledItemDelegate {
    Q_OBJECT
public:
    // Lines the editor shows at once.
    static constexpr int kEditorLines = 5;

    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget *createEditor(QWidget *parent, const QStyleOptionViewItem &option, const QModelIndex &index) const override;
    void setEditorData(QWidget *editor, const QModelIndex &index) const override;
    void setModelData(QWidget *editor, QAbstractItemModel *model, const QModelIndex &index) const override;
    void updateEditorGeometry(QWidget *editor, const QStyleOptionViewItem &option, const QModelIndex &index) const override;

protected:
    bool eventFilter(QObject *editor, QEvent *event) override;
};

} // namespace ronny::widgets

#endif
