// The guided bring-up (Robot > Bring-up...): the robot's calibration read,
// then one page per step (docs/bring-up.md#the-guided-bring-up-what-each-step-computes),
// each with its picture, live figures from the telemetry and a result,
// and last the write to the robot with its read-back, and the calibration
// file. The steps may be done in any order and skipped; a skipped step
// leaves the robot's field as it is. Not modal: the person drives the robot
// with the main window meanwhile.
#ifndef RONNY_STATION_BRINGUP_DIALOG_HPP
#define RONNY_STATION_BRINGUP_DIALOG_HPP

#include <QDialog>
#include <QListWidget>
#include <QPointer>
#include <QStackedWidget>
#include <vector>

#include "bringup/telemetry_tally.hpp"
#include "station/bringup_step.hpp"
#include "station/bringup_write_page.hpp"
#include "station/calibration_exchange.hpp"

namespace ronny::link {
class Link;
struct DecodedBatch;
} // namespace ronny::link

namespace ronny::station {

class BringupDialog : public QDialog {
    Q_OBJECT
public:
    explicit BringupDialog(session::Session &session, QWidget *parent = nullptr);

    // Reads the robot's calibration (also when the dialog is shown).
    void readRobot();

    QListWidget *stepList() const { return list_; }
    QPushButton *readButton() const { return read_; }
    QLabel *readStatus() const { return readStatus_; }
    const std::vector<BringupStep *> &steps() const { return steps_; }
    template <typename Step> Step *step() const
    {
        for (BringupStep *each : steps_)
            if (auto *wanted = qobject_cast<Step *>(each))
                return wanted;
        return nullptr;
    }
    BringupWritePage *writePage() const { return writePage_; }
    // What the steps found (and a loaded file before them); what the robot
    // held when read.
    const bringup::CalibrationSet &found() const { return found_; }
    const bringup::CalibrationSet &robotCalibration() const { return inUse_; }
    const CalibrationExchange &exchange() const { return exchange_; }

protected:
    void showEvent(QShowEvent *event) override;

private:
    void addPage(const QString &title, QWidget *page);
    void followLink(link::Link *link);
    void onBatch(const link::DecodedBatch &batch);
    void recomputeFound();
    void showMarks();
    void onExchangeFinished();
    void writeFound();
    void saveCalibration(const QString &path);
    void loadCalibration(const QString &path);
    QString suggestedPath() const;

    session::Session &session_;
    bringup::TelemetryTally tally_;
    bringup::CalibrationSet inUse_;
    bringup::CalibrationSet found_;
    bringup::CalibrationSet loaded_;
    bringup::CalibrationSet readBack_;
    BringupContext context_;
    CalibrationExchange exchange_;
    bool writing_ = false;
    QPointer<link::Link> link_;

    QListWidget *list_;
    QStackedWidget *pages_;
    QPushButton *read_;
    QLabel *readStatus_;
    std::vector<BringupStep *> steps_;
    BringupWritePage *writePage_;
};

} // namespace ronny::station

#endif
