// A one-line label that gives way on a narrow screen: when its text does not
// fit it draws the text elided ("errors: unknown hea…") and its tooltip
// carries the whole text. text() is always the whole text.
#ifndef RONNY_WIDGETS_ELIDED_LABEL_HPP
#define RONNY_WIDGETS_ELIDED_LABEL_HPP

#include <QLabel>

namespace ronny::widgets {

class ElidedLabel : public QLabel {
    Q_OBJECT
public:
    explicit ElidedLabel(QWidget *parent = nullptr);

    void setText(const QString &text);
    // A tooltip shown always (after the whole text when elided).
    void setExplanation(const QString &explanation);
    bool isElided() const;

    // Room for a few characters: the layout may shrink it that far.
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void updateToolTip();

    QString explanation_;
};

} // namespace ronny::widgets

#endif
