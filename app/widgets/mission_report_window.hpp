// A mission report shown in the station: the page as saved beside the
// recording (scaled to the window's width, scrolled), and where it was
// saved or why it could not be. Not modal: the station goes on behind it,
// and Mission > Mission report shows it again.
#ifndef RONNY_WIDGETS_MISSION_REPORT_WINDOW_HPP
#define RONNY_WIDGETS_MISSION_REPORT_WINDOW_HPP

#include <QDialog>
#include <QLabel>
#include <QScrollArea>

#include "widgets/mission_report.hpp"

namespace ronny::widgets {

class MissionReportWindow : public QDialog {
    Q_OBJECT
public:
    explicit MissionReportWindow(QWidget *parent = nullptr);

    void showReport(const MadeReport &report);
    QLabel *pageLabel() const { return page_; }
    QString savedText() const { return saved_->text(); }
    // The page as shown: the report's, unscaled (null before one).
    const QImage &shownPage() const { return shown_; }

protected:
    // The scroll area's viewport resized (the window, or its layout at the
    // first show): the page follows its width.
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void scalePage();

    QScrollArea *scroll_;
    QLabel *page_;
    QLabel *saved_;
    QImage shown_;
};

} // namespace ronny::widgets

#endif
