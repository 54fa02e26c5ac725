// The protocol inspector panel (live and in replay): the decoded messages with
// time, direction, header and fields, errors in red, filters by direction,
// by several message types at once and by text, and the raw bytes of the
// selected row in hex. The type column is always as wide as the longest type
// name seen. It follows new rows while the view is at the bottom, as a
// terminal does, and stays where the user scrolled to otherwise.
#ifndef RONNY_WIDGETS_PROTOCOL_INSPECTOR_HPP
#define RONNY_WIDGETS_PROTOCOL_INSPECTOR_HPP

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QTableView>
#include <QToolButton>
#include <QWidget>
#include <bitset>

#include "model/protocol_log.hpp"
#include "widgets/error_row_colours.hpp"
#include "widgets/inspector_filter.hpp"

namespace ronny::widgets {

class ProtocolInspector : public QWidget {
    Q_OBJECT
public:
    explicit ProtocolInspector(model::ProtocolLog &log, QWidget *parent = nullptr);

    // Shows only rows of this type (empty: every row).
    void setTypeFilter(const QString &type);
    // Shows rows of any of these types (empty: every row).
    void setTypeFilter(const QSet<QString> &types);
    void setDirectionFilter(DirectionFilter direction);
    void setTextFilter(const QString &text);

    QComboBox *directionBox() const { return direction_; }
    // The types seen so far, checkable; none checked shows every type.
    QListWidget *typeList() const { return types_; }
    QToolButton *typeButton() const { return typeButton_; }
    QLineEdit *textField() const { return text_; }
    QTableView *table() const { return table_; }
    QLabel *hexLabel() const { return hex_; }
    int visibleRows() const { return filter_.rowCount(); }
    // Whether new rows scroll into view (the view is at its bottom).
    bool isFollowing() const { return following_; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void noteTypes(const QModelIndex &parent, int first, int last);
    void applyCheckedTypes();
    void fitTypeColumn();
    void showSelected();

    model::ProtocolLog &log_;
    ErrorRowColours colours_;
    InspectorFilter filter_;
    QComboBox *direction_;
    QToolButton *typeButton_;
    QListWidget *types_;
    QLineEdit *text_;
    QTableView *table_;
    QLabel *hex_;
    bool following_ = true;
    // The types already in the list, by message id (and one for decoder
    // errors); the list keeps every type seen, so this is never cleared.
    static constexpr std::size_t kErrorTypeKey = RONNY_MSG_COUNT + 1;
    std::bitset<kErrorTypeKey + 1> seenTypes_;
};

} // namespace ronny::widgets

#endif
