// The plot's cached labels land where QPainter::drawText would put them,
// follow a font change, and the cache stays bounded.
#include <QImage>
#include <QPainter>
#include <gtest/gtest.h>

#include "widgets/label_cache.hpp"

using namespace ronny::widgets;

namespace {
const QRectF kBox(20, 10, 160, 40);

// The bounding box of the non-white pixels.
QRect inkOf(const QImage &image)
{
    QRect ink;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            if (image.pixel(x, y) != qRgb(255, 255, 255)) {
                ink = ink.united(QRect(x, y, 1, 1));
            }
        }
    }
    return ink;
}

template <typename Draw> QImage rendered(const QFont &font, Draw draw)
{
    QImage image(200, 60, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setFont(font);
    painter.setPen(Qt::black);
    draw(painter);
    return image;
}

void expectClose(const QRect &actual, const QRect &expected)
{
    EXPECT_LE(std::abs(actual.left() - expected.left()), 1) << "left";
    EXPECT_LE(std::abs(actual.top() - expected.top()), 1) << "top";
    EXPECT_LE(std::abs(actual.width() - expected.width()), 1) << "width";
    EXPECT_LE(std::abs(actual.height() - expected.height()), 1) << "height";
}
} // namespace

TEST(LabelCache, PlacesTextAsDrawTextDoesForEveryAlignment)
{
    const QFont font(QStringLiteral("Sans"), 10);
    const Qt::Alignment alignments[] = {Qt::AlignLeft, Qt::AlignRight, Qt::AlignHCenter,
                                        Qt::AlignRight | Qt::AlignVCenter, Qt::AlignLeft | Qt::AlignVCenter};
    LabelCache cache;
    for (const Qt::Alignment alignment : alignments) {
        const QString text = QStringLiteral("1234 s");
        const QRect expected =
            inkOf(rendered(font, [&](QPainter &painter) { painter.drawText(kBox, static_cast<int>(alignment), text); }));
        ASSERT_FALSE(expected.isEmpty());
        // Twice: the first draw lays the label out, the second uses the cache.
        for (int pass = 0; pass < 2; ++pass) {
            const QRect actual = inkOf(rendered(font, [&](QPainter &painter) { cache.draw(painter, kBox, alignment, text); }));
            SCOPED_TRACE(testing::Message() << "alignment " << alignment << ", pass " << pass);
            expectClose(actual, expected);
        }
    }
    EXPECT_EQ(cache.size(), 1);
}

TEST(LabelCache, FollowsAFontChange)
{
    LabelCache cache;
    const QString text = QStringLiteral("250");
    const QRect small = inkOf(rendered(QFont(QStringLiteral("Sans"), 8),
                                       [&](QPainter &painter) { cache.draw(painter, kBox, Qt::AlignLeft, text); }));
    const QRect large = inkOf(rendered(QFont(QStringLiteral("Sans"), 16),
                                       [&](QPainter &painter) { cache.draw(painter, kBox, Qt::AlignLeft, text); }));
    EXPECT_GT(large.width(), small.width() + 4);
    EXPECT_GT(large.height(), small.height() + 2);
}

TEST(LabelCache, StaysBoundedWhateverItIsAskedToDraw)
{
    LabelCache cache;
    rendered(QFont(), [&](QPainter &painter) {
        for (int i = 0; i < 3 * LabelCache::kMaxLabels; ++i) {
            cache.draw(painter, kBox, Qt::AlignLeft, QString::number(i));
            ASSERT_LE(cache.size(), LabelCache::kMaxLabels);
        }
    });
    EXPECT_GT(cache.size(), 0);
}
