#include "widgets/summary_label.hpp"

#include <QEvent>
#include <QTextLayout>

namespace ronny::widgets {

namespace {
struct FittedText {
    QString shown;
    bool cut = false;
};

// The lines `text` wraps into at `width`, at most `maxLines`; what does not
// fit goes into the last one, elided.
FittedText fitLines(const QString &text, const QFont &font, int width, int maxLines)
{
    QString flowing = text.trimmed();
    flowing.replace(QLatin1Char('\n'), QChar::LineSeparator);
    QTextLayout layout(flowing, font);
    layout.beginLayout();
    QList<QTextLine> lines;
    for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
        line.setLineWidth(width);
        lines << line;
    }
    layout.endLayout();
    FittedText fitted;
    QStringList shown;
    for (qsizetype i = 0; i < lines.size() && i < maxLines; ++i) {
        const bool last = i == maxLines - 1;
        const int start = lines[i].textStart();
        QString part = last ? flowing.mid(start) : flowing.mid(start, lines[i].textLength());
        part.replace(QChar::LineSeparator, QLatin1Char(' '));
        part = part.trimmed();
        if (last) {
            const QString elided = QFontMetrics(font).elidedText(part, Qt::ElideRight, width);
            fitted.cut = elided != part || lines.size() > maxLines;
            part = elided;
        }
        shown << part;
    }
    fitted.shown = shown.join(QLatin1Char('\n'));
    return fitted;
}
} // namespace

SummaryLabel::SummaryLabel(int maxLines, QWidget *parent) : QLabel(parent), maxLines_(std::max(1, maxLines))
{
    setTextFormat(Qt::PlainText);
    setWordWrap(false);
    // The width comes from the layout, never from the text: refit() wraps
    // the text into whatever width the label gets.
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
}

void SummaryLabel::setFullText(const QString &text)
{
    fullText_ = text;
    refit();
}

QSize SummaryLabel::minimumSizeHint() const
{
    return QSize(fontMetrics().horizontalAdvance(QStringLiteral("Mmmm…")), QLabel::minimumSizeHint().height());
}

void SummaryLabel::resizeEvent(QResizeEvent *event)
{
    QLabel::resizeEvent(event);
    refit();
}

void SummaryLabel::changeEvent(QEvent *event)
{
    QLabel::changeEvent(event);
    if (event->type() == QEvent::FontChange) {
        refit();
    }
}

void SummaryLabel::refit()
{
    const int width = std::max(1, contentsRect().width() - 2 * margin() - 2 * std::max(0, indent()));
    const FittedText fitted = fitLines(fullText_, font(), width, maxLines_);
    if (fitted.shown != text()) {
        setText(fitted.shown);
    }
    setToolTip(fitted.cut ? fullText_ : QString());
    if (fitted.cut != cut_) {
        cut_ = fitted.cut;
        emit cutChanged(cut_);
    }
}

QString firstLineOf(const QString &text)
{
    const QString trimmed = text.trimmed();
    const qsizetype end = trimmed.indexOf(QLatin1Char('\n'));
    return end < 0 ? trimmed : trimmed.left(end).trimmed() + QStringLiteral(" …");
}

} // namespace ronny::widgets
