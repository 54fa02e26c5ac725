// A label for messages of any length (an error that lists twenty problems,
// a system's reason): it shows at most a given number of lines at its
// current width, the last one elided ("…"), and never grows taller than
// that. fullText() and the tooltip keep the whole message, for a Details
// button or a glance.
#ifndef RONNY_WIDGETS_SUMMARY_LABEL_HPP
#define RONNY_WIDGETS_SUMMARY_LABEL_HPP

#include <QLabel>

namespace ronny::widgets {

class SummaryLabel : public QLabel {
    Q_OBJECT
public:
    explicit SummaryLabel(int maxLines, QWidget *parent = nullptr);

    void setFullText(const QString &text);
    QString fullText() const { return fullText_; }
    // Part of the message is not shown (more lines, or an elided last line).
    bool isCut() const { return cut_; }
    int maxLines() const { return maxLines_; }

    QSize minimumSizeHint() const override;

signals:
    // isCut() changed (the width changed, or the text).
    void cutChanged(bool cut);

protected:
    void resizeEvent(QResizeEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    void refit();

    int maxLines_;
    QString fullText_;
    bool cut_ = false;
};

// The message's first line, with "…" when more of it follows: for places
// that have a single line (a status bar).
QString firstLineOf(const QString &text);

} // namespace ronny::widgets

#endif
