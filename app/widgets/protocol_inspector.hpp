// The protocol inspector panel (live and in replay): the decoded messages with
// time, direction, header and fields, errors in red, a filter by type and the
// raw bytes of the selected row in hex. It follows new rows while the view
// is at the bottom, as a terminal does, and stays where the user scrolled
// to otherwise.
#ifndef RONNY_WIDGETS_PROTOCOL_INSPECTOR_HPP
#define RONNY_WIDGETS_PROTOCOL_INSPECTOR_HPP

#include <QComboBox>
#include <QLabel>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QWidget>

#include "model/protocol_log.hpp"
#include "widgets/error_row_colours.hpp"

namespace ronny::widgets {

class ProtocolInspector : public QWidget {
    Q_OBJECT
public:
    explicit ProtocolInspector(model::ProtocolLog &log, QWidget *parent = nullptr);

    // Shows only rows of this type (empty: every row).
    void setTypeFilter(const QString &type);
    QComboBox *typeBox() const { return types_; }
    QTableView *table() const { return table_; }
    QLabel *hexLabel() const { return hex_; }
    int visibleRows() const { return filter_.rowCount(); }
    // Whether new rows scroll into view (the view is at its bottom).
    bool isFollowing() const { return following_; }

private:
    void noteTypes(const QModelIndex &parent, int first, int last);
    void showSelected();

    model::ProtocolLog &log_;
    ErrorRowColours colours_;
    QSortFilterProxyModel filter_;
    QComboBox *types_;
    QTableView *table_;
    QLabel *hex_;
    bool following_ = true;
};

} // namespace ronny::widgets

#endif
