// The notice above the map when the robot's bytes read as the other
// dialect (model::DialectCheck): what gave it away, a button that switches
// the link to that dialect, and Dismiss.
#ifndef RONNY_WIDGETS_DIALECT_NOTICE_HPP
#define RONNY_WIDGETS_DIALECT_NOTICE_HPP

#include <QFrame>
#include <QPushButton>

#include "protocol/ronny_protocol.h"
#include "widgets/summary_label.hpp"

namespace ronny::widgets {

class DialectNotice : public QFrame {
    Q_OBJECT
public:
    explicit DialectNotice(QWidget *parent = nullptr);

    void showSuggestion(ronny_dialect dialect, const QString &evidence);
    QString text() const { return label_->fullText(); }
    QPushButton *switchButton() const { return switch_; }
    QPushButton *dismissButton() const { return dismiss_; }

signals:
    void switchRequested(ronny_dialect dialect);

private:
    SummaryLabel *label_;
    QPushButton *switch_;
    QPushButton *dismiss_;
    ronny_dialect suggested_ = RONNY_DIALECT_STANDARD;
};

} // namespace ronny::widgets

#endif
