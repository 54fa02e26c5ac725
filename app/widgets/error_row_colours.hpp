// How the protocol inspector shows decoder errors: the rows the log marks
// with ProtocolLog::IsErrorRole in dark red on light red (light red on dark
// red with a dark desktop palette), suspect frames (ProtocolLog::SuspectRole)
// in brown on light amber (amber on dark brown). A pass-through
// model between the log and the view, so the log itself knows no colours.
#ifndef RONNY_WIDGETS_ERROR_ROW_COLOURS_HPP
#define RONNY_WIDGETS_ERROR_ROW_COLOURS_HPP

#include <QIdentityProxyModel>

namespace ronny::widgets {

class ErrorRowColours : public QIdentityProxyModel {
    Q_OBJECT
public:
    using QIdentityProxyModel::QIdentityProxyModel;

    QVariant data(const QModelIndex &index, int role) const override;
};

} // namespace ronny::widgets

#endif
