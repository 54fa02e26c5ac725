// One notice for the banner area: a message in the colours of a problem
// (palette_colours: problemNoticeColours), at most two lines of it, a
// Details button when the message is longer (it shows the whole of it) and
// a Dismiss button that hides the banner. However long the message, the
// banner takes two lines of the window.
#ifndef RONNY_WIDGETS_MESSAGE_BANNER_HPP
#define RONNY_WIDGETS_MESSAGE_BANNER_HPP

#include <QFrame>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>

#include "widgets/summary_label.hpp"

namespace ronny::widgets {

class MessageBanner : public QFrame {
    Q_OBJECT
public:
    // The lines of the message the banner shows at most.
    static constexpr int kShownLines = 2;

    explicit MessageBanner(QWidget *parent = nullptr);

    // Shows `text` (replacing what was shown).
    void showMessage(const QString &text);
    // The whole message.
    QString text() const { return label_->fullText(); }
    // What the banner shows of it.
    QString shownText() const { return label_->text(); }
    SummaryLabel *label() const { return label_; }
    QPushButton *detailsButton() const { return details_; }
    QPushButton *dismissButton() const { return dismiss_; }
    // The window Details opened, while it is open.
    QMessageBox *detailsWindow() const { return detailsWindow_; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void showDetails();
    void applyColours();

    SummaryLabel *label_;
    QPushButton *details_;
    QPushButton *dismiss_;
    QPointer<QMessageBox> detailsWindow_;
    bool colouring_ = false;
};

} // namespace ronny::widgets

#endif
