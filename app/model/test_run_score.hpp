// The scored test run of the current session (runscore::RunScorer) as a
// model: fed the robot's messages with the others (StationModels), it
// signals each straight the regulator finished, so the tuning panel shows
// the straight's error as soon as the robot turns. Rebuilt like every model
// when a replay seeks: it shows the run up to the replay's clock.
#ifndef RONNY_MODEL_TEST_RUN_SCORE_HPP
#define RONNY_MODEL_TEST_RUN_SCORE_HPP

#include <QObject>

#include "recording/timed_event.hpp"
#include "runscore/run_scorer.hpp"

namespace ronny::model {

class TestRunScore : public QObject {
    Q_OBJECT
public:
    explicit TestRunScore(QObject *parent = nullptr);

    const runscore::RunScorer &scorer() const { return scorer_; }

    // One event the robot sent (not a suspect one); signals nothing yet.
    void add(const recording::TimedEvent &event);
    // The batch is done: changed() when a straight ended in it.
    void endBatch();
    void clear();

signals:
    // A straight ended, or the run was cleared.
    void changed();

private:
    runscore::RunScorer scorer_;
    int shownStraights_ = 0;
};

} // namespace ronny::model

#endif
