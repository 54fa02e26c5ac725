#include "model/test_run_score.hpp"

namespace ronny::model {

TestRunScore::TestRunScore(QObject *parent) : QObject(parent) {}

void TestRunScore::add(const recording::TimedEvent &event) { scorer_.apply(event); }

void TestRunScore::endBatch()
{
    if (scorer_.straightCount() != shownStraights_) {
        shownStraights_ = scorer_.straightCount();
        emit changed();
    }
}

void TestRunScore::clear()
{
    scorer_.clear();
    shownStraights_ = 0;
    emit changed();
}

} // namespace ronny::model
