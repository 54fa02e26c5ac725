#include "widgets/palette_colours.hpp"

#include <QStyle>
#include <QStyleFactory>
#include <algorithm>
#include <cmath>
#include <memory>

namespace ronny::widgets {

QPalette lightPalette()
{
    const std::unique_ptr<QStyle> fusion(QStyleFactory::create(QStringLiteral("Fusion")));
    return fusion ? fusion->standardPalette() : QPalette(QColor(0xef, 0xef, 0xef));
}

QPalette darkPalette()
{
    const QColor text(0xe6, 0xe6, 0xe6);
    const QColor window(0x30, 0x30, 0x30);
    QPalette dark(QColor(0x3a, 0x3a, 0x3a), window); // button, window; Qt derives the shades
    dark.setColor(QPalette::WindowText, text);
    dark.setColor(QPalette::Base, QColor(0x1e, 0x1e, 0x1e));
    dark.setColor(QPalette::AlternateBase, QColor(0x2a, 0x2a, 0x2a));
    dark.setColor(QPalette::Text, text);
    dark.setColor(QPalette::ButtonText, text);
    dark.setColor(QPalette::Mid, QColor(0x60, 0x60, 0x60));
    dark.setColor(QPalette::ToolTipBase, QColor(0x20, 0x20, 0x20));
    dark.setColor(QPalette::ToolTipText, text);
    dark.setColor(QPalette::PlaceholderText, QColor(0x9a, 0x9a, 0x9a));
    dark.setColor(QPalette::Highlight, QColor(0x2a, 0x82, 0xda));
    dark.setColor(QPalette::HighlightedText, Qt::white);
    dark.setColor(QPalette::Link, QColor(0x6c, 0xb4, 0xff));
    const QColor disabled(0x80, 0x80, 0x80);
    for (const QPalette::ColorRole role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText}) {
        dark.setColor(QPalette::Disabled, role, disabled);
    }
    return dark;
}

bool isDarkPalette(const QPalette &palette) { return palette.color(QPalette::Base).lightnessF() < 0.5; }

QColor mixedColour(const QColor &a, const QColor &b, double share)
{
    // Whole 8-bit channels: what is drawn is what a pixel can hold.
    const auto channel = [share](int from, int to) { return static_cast<int>(std::lround(from + (to - from) * share)); };
    return QColor(channel(a.red(), b.red()), channel(a.green(), b.green()), channel(a.blue(), b.blue()));
}

QColor errorTextColour(const QPalette &palette)
{
    return isDarkPalette(palette) ? QColor(0xff, 0x80, 0x80) : QColor(0xb0, 0x00, 0x00);
}

NoticeColours problemNoticeColours(const QPalette &palette)
{
    if (isDarkPalette(palette)) {
        return {QColor(0x6a, 0x1c, 0x1c), QColor(0xf4, 0xf4, 0xf4)};
    }
    return {QColor(0xfa, 0xd7, 0xd2), Qt::black};
}

NoticeColours goodNewsNoticeColours(const QPalette &palette)
{
    if (isDarkPalette(palette)) {
        return {QColor(0x1c, 0x4f, 0x1c), QColor(0xf4, 0xf4, 0xf4)};
    }
    return {QColor(0xd7, 0xf0, 0xd7), Qt::black};
}

void applyNoticeColours(QWidget &widget, const NoticeColours &colours)
{
    QPalette notice = widget.palette();
    notice.setColor(QPalette::Window, colours.background);
    notice.setColor(QPalette::WindowText, colours.text);
    widget.setPalette(notice);
    widget.setBackgroundRole(QPalette::Window);
    widget.setForegroundRole(QPalette::WindowText);
    widget.setAutoFillBackground(true);
}

QColor armedColour(const QPalette &palette)
{
    return isDarkPalette(palette) ? QColor(0xff, 0xa8, 0x30) : QColor(0xd9, 0x7a, 0x00);
}

void paintFrame(QPainter &painter, const QRect &rect, int width, const QColor &colour)
{
    painter.fillRect(QRect(rect.left(), rect.top(), rect.width(), width), colour);
    painter.fillRect(QRect(rect.left(), rect.bottom() - width + 1, rect.width(), width), colour);
    painter.fillRect(QRect(rect.left(), rect.top(), width, rect.height()), colour);
    painter.fillRect(QRect(rect.right() - width + 1, rect.top(), width, rect.height()), colour);
}

namespace {
double relativeLuminance(const QColor &colour)
{
    const auto linear = [](double channel) {
        return channel <= 0.03928 ? channel / 12.92 : std::pow((channel + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * linear(colour.redF()) + 0.7152 * linear(colour.greenF()) + 0.0722 * linear(colour.blueF());
}
} // namespace

double contrastRatio(const QColor &a, const QColor &b)
{
    const double la = relativeLuminance(a);
    const double lb = relativeLuminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

} // namespace ronny::widgets
