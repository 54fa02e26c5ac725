// The sensor history plot: pause keeps the view while data arrives, the CSV
// export is the data shown, out-of-range readings are gaps, and zoom, pan,
// cursor and toggles do what they say.
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "model/sensor_history.hpp"
#include "tests/support/sensor_samples.hpp"
#include "widgets/axis_ticks.hpp"
#include "widgets/sensor_plot.hpp"

using namespace ronny::model;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {
bool hasOutOfRangeValue(const std::vector<QPolygonF> &lines)
{
    for (const QPolygonF &line : lines) {
        for (const QPointF &point : line) {
            if (point.y() == 0 || point.y() == 65535 || std::isnan(point.y())) {
                return true;
            }
        }
    }
    return false;
}

// What the plot draws, found the slow way: every point of each pixel column
// (or every point, when there are few), its first lowest and first highest
// drawn in time order, broken at gaps and across outages.
std::vector<QPolygonF> linesByWalkingEveryPoint(const SensorHistory &history, int series, TimeRange range,
                                                int widthPx)
{
    const auto &points = history.series(series);
    const auto before = [](const QPointF &point, double t) { return point.x() < t; };
    auto begin = std::lower_bound(points.begin(), points.end(), range.from, before);
    begin = begin == points.begin() ? begin : std::prev(begin);
    auto end = std::lower_bound(points.begin(), points.end(), range.to, before);
    end = end == points.end() ? end : std::next(end);
    std::vector<QPolygonF> lines(1);
    const auto breakLine = [&] {
        if (!lines.back().isEmpty()) {
            lines.emplace_back();
        }
    };
    double column = range.span() / widthPx;
    std::optional<double> lastX;
    if (end - begin <= 2 * widthPx) {
        column = 0; // few points: every one is drawn
    }
    for (auto it = begin; it != end;) {
        const double columnEnd =
            column > 0 ? range.from + (std::floor((it->x() - range.from) / column) + 1) * column : it->x();
        const QPointF *low = nullptr;
        const QPointF *high = nullptr;
        bool gap = false;
        for (const auto first = it; it != end && (it == first || it->x() < columnEnd); ++it) {
            if (std::isnan(it->y())) {
                gap = true;
            } else {
                low = !low || it->y() < low->y() ? &*it : low;
                high = !high || it->y() > high->y() ? &*it : high;
            }
        }
        if (low) {
            const QPointF &first = low->x() <= high->x() ? *low : *high;
            const QPointF &second = low->x() <= high->x() ? *high : *low;
            if (lastX && history.outageBetween(*lastX, first.x())) {
                breakLine();
            }
            lines.back() << first;
            if (column > 0) {
                lines.back() << second;
            }
            lastX = second.x();
        }
        if (gap) {
            breakLine();
        }
    }
    if (lines.back().isEmpty()) {
        lines.pop_back();
    }
    return lines;
}

} // namespace

TEST(SensorPlot, PauseKeepsTheViewWhileDataKeepsArriving)
{
    SensorHistory history;
    SensorPlot plot(history);
    plot.resize(600, 240);
    fillSeconds(history, 0, 60);
    EXPECT_FALSE(plot.isFrozen());
    EXPECT_NEAR(plot.viewRange().to, history.lastTime(), 1e-9);
    EXPECT_NEAR(plot.viewRange().span(), SensorPlot::kDefaultSpanSeconds, 1e-9);

    plot.freeze();
    const TimeRange frozen = plot.viewRange();
    const QImage before = plot.grab().toImage();
    fillSeconds(history, 60.2, 120);
    EXPECT_NEAR(history.lastTime(), 120.1, 1e-6); // the data did arrive
    plot.pan(0); // moving the paused view still shows only what was there at the pause
    EXPECT_EQ(plot.viewRange().from, frozen.from);
    EXPECT_EQ(plot.viewRange().to, frozen.to);
    EXPECT_EQ(plot.grab().toImage(), before);

    plot.follow();
    EXPECT_NEAR(plot.viewRange().to, history.lastTime(), 1e-9);
    EXPECT_NE(plot.grab().toImage(), before);
}

TEST(SensorPlot, CsvExportIsTheShownRangeOfTheData)
{
    SensorHistory history;
    SensorPlot plot(history);
    addOdometry(history, 0.5, 100);
    addRelay(history, 1.0, 140, 150, 210, 205, 880);
    addOdometry(history, 1.5, 25);
    addRelay(history, 2.0, 0, 153, 65535, 200, 300);
    addOdometry(history, 2.5, -5);
    addRelay(history, 3.0, 100, 101, 102, 103, 104);
    addRelay(history, 4.0, 90, 91, 92, 93, 94);
    plot.setFrozenRange({0.9, 3.0});

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("shown.csv"));
    QString error;
    ASSERT_TRUE(plot.exportCsv(path, &error)) << error.toStdString();
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_EQ(QString::fromUtf8(file.readAll()),
              QStringLiteral("t_s,left_rear_mm,left_front_mm,right_front_mm,right_rear_mm,front_mm,driven_mm\n"
                             "1.000000,140,150,210,205,880,100\n"
                             "2.000000,,153,,200,300,125\n"
                             "3.000000,100,101,102,103,104,120\n"));
    EXPECT_FALSE(plot.exportCsv(dir.filePath(QStringLiteral("no/such/folder/x.csv")), &error));
    EXPECT_FALSE(error.isEmpty());

    const QString png = dir.filePath(QStringLiteral("shown.png"));
    ASSERT_TRUE(plot.exportPng(png, &error)) << error.toStdString();
    EXPECT_FALSE(QImage(png).isNull());
}

TEST(SensorPlot, OutOfRangeReadingsAreGapsNotSpikes)
{
    SensorHistory history;
    SensorPlot plot(history);
    addRelay(history, 1, 100, 100, 100, 100, 300);
    addRelay(history, 2, 0, 110, 110, 110, 310);
    addRelay(history, 3, 120, 120, 120, 120, 320);
    addRelay(history, 4, 65535, 130, 130, 130, 330);
    addRelay(history, 5, 140, 140, 140, 140, 340);
    EXPECT_TRUE(std::isnan(history.valueAt(0, 2.5)));
    const auto lines = plot.lines(0, {0, 6}, 500);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_FALSE(hasOutOfRangeValue(lines));
    EXPECT_EQ(plot.lines(1, {0, 6}, 500).size(), 1u);

    // Drawn from per-pixel minima and maxima, a long view keeps its gaps.
    SensorHistory many;
    many.setBufferSeconds(SensorHistory::kWholeSession);
    SensorPlot longPlot(many);
    for (int i = 0; i < 20000; ++i) {
        const uint16_t value = i == 10000 ? 65535 : static_cast<uint16_t>(100 + i % 50);
        addRelay(many, i * 0.1, value, 100, 100, 100, 300);
    }
    const auto decimated = longPlot.lines(0, {0, 2000}, 400);
    EXPECT_EQ(decimated.size(), 2u);
    EXPECT_FALSE(hasOutOfRangeValue(decimated));
    std::size_t points = 0;
    for (const QPolygonF &line : decimated) {
        points += static_cast<std::size_t>(line.size());
    }
    EXPECT_LE(points, 2u * 402u);
}

TEST(SensorPlot, ALongViewDrawsWhatWalkingEveryPointDraws)
{
    // Random readings with out-of-range gaps and outages, some dropped by
    // the buffer's length: the lines and the axis from the history's block
    // extremes are those of every point of each pixel column.
    SensorHistory history;
    history.setBufferSeconds(250);
    SensorPlot plot(history);
    std::mt19937 random(7);
    std::uniform_int_distribution<int> mm(80, 1400);
    std::uniform_int_distribution<int> percent(0, 99);
    double t = 0;
    for (int i = 0; i < 14000; ++i) {
        t += percent(random) == 0 ? 1.5 : 0.01 * (1 + percent(random) % 3);
        const auto reading = [&] {
            const int roll = percent(random);
            return static_cast<uint16_t>(roll < 2 ? 0 : roll < 4 ? 65535 : mm(random));
        };
        addRelay(history, t, reading(), reading(), reading(), reading(), reading());
        addOdometry(history, t + 0.005, std::uniform_int_distribution<int>(-30, 30)(random));
    }
    ASSERT_GT(history.firstTime(), 10); // the oldest went
    const TimeRange ranges[] = {{history.firstTime() - 5, history.lastTime() + 5},
                                {history.firstTime() + 17.3, history.firstTime() + 140.9},
                                {history.lastTime() - 60, history.lastTime()}};
    for (const TimeRange &range : ranges) {
        for (int width : {97, 400, 1000}) {
            for (int series = 0; series < SensorHistory::kSeriesCount; ++series) {
                const auto drawn = plot.lines(series, range, width);
                const auto walked = linesByWalkingEveryPoint(history, series, range, width);
                ASSERT_EQ(drawn, walked) << "series " << series << " width " << width << " from " << range.from;
            }
        }
    }
    double highest = 0;
    for (int series = 0; series < SensorHistory::kIrSeries; ++series) {
        for (const QPointF &point : history.series(series)) {
            highest = std::isnan(point.y()) || point.x() < plot.viewRange().from ? highest : std::max(highest, point.y());
        }
    }
    EXPECT_EQ(plot.irAxisMaximum(), std::ceil(highest * 1.05 / 1000) * 1000); // 5 % headroom
}

TEST(SensorPlot, ZoomPanCursorAndToggles)
{
    SensorHistory history;
    SensorPlot plot(history);
    plot.resize(600, 240);
    fillSeconds(history, 0, 100);
    plot.setFrozenRange({40, 80});
    plot.zoom(2, 60);
    EXPECT_NEAR(plot.viewRange().from, 50, 1e-9);
    EXPECT_NEAR(plot.viewRange().to, 70, 1e-9);
    plot.pan(-5);
    EXPECT_NEAR(plot.viewRange().from, 45, 1e-9);

    addRelay(history, 101, 140, 150, 0, 205, 880);
    addOdometry(history, 101.05, 7);
    plot.setCursorTime(101.06);
    const QString text = plot.cursorText();
    EXPECT_TRUE(text.contains(QStringLiteral("left rear 140 mm"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("right front -"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("front 880 mm"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("distance driven %1 mm").arg(history.valueAt(SensorHistory::kDrivenSeries, 101.06))));
    plot.setSeriesVisible(0, false);
    EXPECT_FALSE(plot.cursorText().contains(QStringLiteral("left rear")));
}

TEST(SensorPlot, AxesHaveNiceTicksAndTheExportALegendButNoPausedMark)
{
    EXPECT_DOUBLE_EQ(niceStep(30, 6), 5);
    EXPECT_DOUBLE_EQ(niceStep(1000, 5), 200);
    EXPECT_DOUBLE_EQ(niceStep(3, 4), 1);
    EXPECT_DOUBLE_EQ(niceStep(600, 6), 100);
    const std::vector<double> ticks = ticksIn(12.3, 41, 5);
    EXPECT_EQ(ticks, (std::vector<double>{15, 20, 25, 30, 35, 40}));
    EXPECT_EQ(timeTickLabel(20, 5), QStringLiteral("20 s"));
    EXPECT_EQ(timeTickLabel(2.5, 0.5), QStringLiteral("2.5 s"));
    EXPECT_EQ(timeTickLabel(150, 60), QStringLiteral("2:30"));

    SensorHistory history;
    fillSeconds(history, 0, 30);
    SensorPlot plot(history);
    plot.resize(600, 240);
    // The grid: lines of the mid colour across the plot area at several
    // heights (more than the frame's two).
    const QImage shown = plot.grab().toImage();
    int gridRows = 0;
    for (int y = 30; y < shown.height() - 24; ++y) {
        int midPixels = 0;
        for (int x = 60; x < shown.width() - 70; ++x) {
            const QColor pixel = shown.pixelColor(x, y);
            midPixels += pixel != plot.palette().color(QPalette::Base) && pixel.saturation() < 20;
        }
        gridRows += midPixels > (shown.width() - 130) / 2;
    }
    EXPECT_GE(gridRows, 4);

    plot.freeze();
    const QImage paused = plot.grab().toImage();
    const QImage exported = plot.exportImage();
    // A picture to read on a page, whatever the size of the plot on screen
    // (the 600 px plot here; a narrow dock's was exported at 402 px).
    const QSize plotSize = SensorPlot::exportPlotSize();
    EXPECT_GE(plotSize.width(), 1200);
    EXPECT_EQ(exported.width(), plotSize.width());
    EXPECT_GT(exported.height(), plotSize.height()); // the legend under the plot
    // The plot part of the export is the view without the "paused" mark,
    // which the window does show; drawn at the export's size, it is the
    // window's picture of a plot that size.
    plot.follow();
    const QImage following = plot.grab().toImage();
    EXPECT_NE(paused, following);
    SensorPlot large(history);
    large.resize(plotSize);
    EXPECT_EQ(exported.copy(QRect(QPoint(), plotSize)).convertToFormat(QImage::Format_RGB32),
              large.grab().toImage().convertToFormat(QImage::Format_RGB32));
    // Every series has its entry in the legend, whole, inside the picture,
    // also when the picture is narrow (the entries wrap to a second row).
    for (double width : {double(plotSize.width()), 402.0}) {
        const auto entries = plot.legendLayout(width);
        ASSERT_EQ(entries.size(), static_cast<std::size_t>(SensorHistory::kSeriesCount));
        for (const auto &entry : entries) {
            EXPECT_LE(entry.place.right(), width) << "series " << entry.series << " at width " << width;
        }
    }
    // The legend shows each visible series in its colour.
    const QImage legend = exported.copy(0, plotSize.height(), exported.width(), exported.height() - plotSize.height());
    for (int series = 0; series < SensorHistory::kSeriesCount; ++series) {
        bool found = false;
        for (int y = 0; y < legend.height() && !found; ++y) {
            for (int x = 0; x < legend.width() && !found; ++x) {
                found = legend.pixelColor(x, y) == seriesColor(series, plot.palette());
            }
        }
        EXPECT_TRUE(found) << "series " << series << " missing from the legend";
    }
}

namespace {
// The rows of `image` inside `area` where a pixel has `colour`.
std::vector<int> rowsWithColour(const QImage &image, const QRectF &area, const QColor &colour)
{
    std::vector<int> rows;
    for (int y = static_cast<int>(area.top()); y <= static_cast<int>(area.bottom()); ++y) {
        for (int x = static_cast<int>(area.left()) + 1; x < static_cast<int>(area.right()); ++x) {
            if (image.pixelColor(x, y) == colour) {
                rows.push_back(y);
                break;
            }
        }
    }
    return rows;
}
} // namespace

TEST(SensorPlot, TheDistanceDrivenStaysWhileTheRobotStandsStillAndItsTopIsOffTheFrame)
{
    SensorHistory history;
    // 45.3 m driven in the first 9 s, then standing still for 51 s: only
    // IR readings arrive (no odometry: the robot sends none while still).
    for (int step = 1; step <= 453; ++step) {
        addOdometry(history, step * 0.02, 100);
    }
    for (double t = 0.2; t <= 60; t += 0.2) {
        addRelay(history, t, 140, 150, 210, 205, 880);
    }
    ASSERT_EQ(history.valueAt(SensorHistory::kDrivenSeries, 59), 45300);
    SensorPlot plot(history);
    plot.resize(600, 240);
    for (int series = 0; series < SensorHistory::kIrSeries; ++series) {
        plot.setSeriesVisible(series, false); // the driven line alone
    }
    // The view: the last 30 s, when the robot stood still.
    ASSERT_GT(plot.viewRange().from, 10);
    EXPECT_GE(plot.drivenAxisMaximum(), 45300); // not 0-100
    const QImage image = plot.grab().toImage();
    const QRectF area = plot.plotAreaFor(plot.size());
    const std::vector<int> rows =
        rowsWithColour(image, area, seriesColor(SensorHistory::kDrivenSeries, plot.palette()));
    ASSERT_FALSE(rows.empty()) << "the distance driven is not drawn while the robot stands still";
    // One level line, clear of the frame's top.
    EXPECT_LE(rows.back() - rows.front(), 1);
    EXPECT_GE(rows.front(), area.top() + 3);
    // Across the whole view, to the newest data.
    int drawnColumns = 0;
    for (int x = static_cast<int>(area.left()) + 1; x < static_cast<int>(area.right()); ++x) {
        drawnColumns += image.pixelColor(x, rows.front()) == seriesColor(SensorHistory::kDrivenSeries, plot.palette());
    }
    EXPECT_GE(drawnColumns, static_cast<int>(area.width()) - 4);
}

TEST(SensorPlot, TheCursorReadoutIsBesideTheDataAndFollowsZoom)
{
    SensorHistory history;
    fillSeconds(history, 0, 100);
    SensorPlot plot(history);
    plot.resize(600, 240);
    plot.setFrozenRange({40, 80});
    const QImage without = plot.grab().toImage();
    QString readout;
    QObject::connect(&plot, &SensorPlot::readoutChanged, [&](const QString &text) { readout = text; });
    plot.setCursorTime(60);
    const QImage with = plot.grab().toImage();
    // Inside the plot only the cursor's line differs: no text over the data.
    const QRectF area = plot.plotAreaFor(plot.size());
    const int cursorX = static_cast<int>(std::lround(area.left() + area.width() / 2));
    int otherPixels = 0;
    for (int y = 0; y < with.height(); ++y) {
        for (int x = 0; x < with.width(); ++x) {
            otherPixels += std::abs(x - cursorX) > 1 && with.pixel(x, y) != without.pixel(x, y);
        }
    }
    EXPECT_EQ(otherPixels, 0);
    EXPECT_TRUE(readout.startsWith(QStringLiteral("60.000 s: "))) << readout.toStdString();
    // Zoomed around another time, the cursor's x shows another time, and
    // the readout says it.
    plot.zoom(2, 45);
    ASSERT_TRUE(plot.cursorTime());
    EXPECT_NEAR(*plot.cursorTime(), 45 + (60 - 45) / 2.0, 1e-6);
    EXPECT_TRUE(readout.startsWith(QStringLiteral("52.500 s: "))) << readout.toStdString();
    EXPECT_EQ(readout, plot.cursorText());
    plot.setCursorTime(std::nullopt);
    EXPECT_TRUE(readout.isEmpty());
}
