// The scored test run in the tuning panel (model::TestRunScore): a row for
// each straight as soon as the robot leaves it (newest first: when, how
// long, the regulator's RMS and peak error, its zero crossings per metre,
// the settings in force), and a line per regulator setting that totals its
// straights, so the team sees which gains held the line best.
#ifndef RONNY_WIDGETS_TEST_RUN_VIEW_HPP
#define RONNY_WIDGETS_TEST_RUN_VIEW_HPP

#include <QLabel>
#include <QTableWidget>
#include <QWidget>

#include "model/test_run_score.hpp"

namespace ronny::widgets {

class TestRunView : public QWidget {
    Q_OBJECT
public:
    // Rows shown; the model keeps more, and the totals count them all.
    static constexpr int kMaxRows = 200;
    enum Column { Number, At, Length, Rms, Peak, Crossings, Gains, ColumnCount };

    explicit TestRunView(const model::TestRunScore &score, QWidget *parent = nullptr);

    QTableWidget *table() const { return table_; }
    // "KP 3200, KD 4640, trim 4: RMS 11.5 mm, ... (5 straights)", one line per setting.
    QString totalsText() const { return totals_->text(); }

private:
    void showScore();

    const model::TestRunScore &score_;
    QTableWidget *table_;
    QLabel *totals_;
};

} // namespace ronny::widgets

#endif
