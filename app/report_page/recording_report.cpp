#include "report_page/recording_report.hpp"

#include "report_page/driven_path.hpp"
#include "runscore/run_scorer.hpp"

namespace ronny::report_page {

RecordingReport reportOfRecording(recording::RecordStream &stream, const std::string &fileName,
                                  const ReportInputs &inputs, const std::string &reportVersion)
{
    mission::MissionTracker tracker;
    tracker.setJudgeInputs(inputs.judge);
    tracker.setSquaresDrivable(inputs.squaresDrivable);
    runscore::RunScorer scorer;
    stream.readHeader();
    const auto &header = stream.parser().header();
    DrivenPath driven(tracker, header && header->crossedAWire());
    RecordingReport result;
    result.followed = mission::followRecording(stream, tracker, inputs.dialect,
                                               [&driven, &scorer](const recording::TimedEvent &event) {
                                                   scorer.apply(event);
                                                   driven.add(event);
                                               });
    scorer.finish();
    result.report = mission::buildReport(tracker, scorer, result.followed, fileName, reportVersion);
    result.path = driven.track();
    return result;
}

} // namespace ronny::report_page
