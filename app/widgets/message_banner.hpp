// One notice for the banner area: a line of text in the palette's
// highlight colours and a Dismiss button that hides it.
#ifndef RONNY_WIDGETS_MESSAGE_BANNER_HPP
#define RONNY_WIDGETS_MESSAGE_BANNER_HPP

#include <QFrame>
#include <QLabel>
#include <QPushButton>

namespace ronny::widgets {

class MessageBanner : public QFrame {
    Q_OBJECT
public:
    explicit MessageBanner(QWidget *parent = nullptr);

    // Shows `text` (replacing what was shown).
    void showMessage(const QString &text);
    QString text() const { return label_->text(); }
    QPushButton *dismissButton() const { return dismiss_; }

private:
    QLabel *label_;
    QPushButton *dismiss_;
};

} // namespace ronny::widgets

#endif
