// The guided bring-up's last page: the calibration field by field (what
// the robot holds, what the steps found, what the robot read back after
// the write), the write to the robot with its read-back and comparison, and
// the calibration file: saved beside the recordings, or loaded and written
// to a robot.
#ifndef RONNY_STATION_BRINGUP_WRITE_PAGE_HPP
#define RONNY_STATION_BRINGUP_WRITE_PAGE_HPP

#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QWidget>

#include "bringup/calibration_file.hpp"
#include "station/calibration_exchange.hpp"

namespace ronny::station {

class BringupWritePage : public QWidget {
    Q_OBJECT
public:
    BringupWritePage(CalibrationExchange &exchange, QWidget *parent = nullptr);

    // The columns: what the robot held when read, what the steps (or a
    // loaded file) found, what it holds after the write.
    void showCalibration(const bringup::CalibrationSet &robot, const bringup::CalibrationSet &found,
                         const bringup::CalibrationSet &readBack);
    void setSuggestedPath(const QString &path);

    QTableWidget *table() const { return table_; }
    QPushButton *writeButton() const { return write_; }
    QLabel *status() const { return status_; }
    QLineEdit *savePath() const { return savePath_; }
    QPushButton *saveButton() const { return save_; }
    QLineEdit *loadPath() const { return loadPath_; }
    QPushButton *loadButton() const { return load_; }

signals:
    void writeRequested();
    void saveRequested(const QString &path);
    void loadRequested(const QString &path);

private:
    QTableWidget *table_;
    QPushButton *write_;
    QLabel *status_;
    QLineEdit *savePath_;
    QPushButton *save_;
    QLineEdit *loadPath_;
    QPushButton *load_;
};

} // namespace ronny::station

#endif
