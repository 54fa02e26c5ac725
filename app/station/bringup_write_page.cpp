#include "station/bringup_write_page.hpp"

#include <QFileDialog>
#include <QGridLayout>
#include <QHeaderView>
#include <QVBoxLayout>

namespace ronny::station {

using bringup::CalUnit;

namespace {

int calibrationRowCount()
{
    return bringup::fieldCount(CalUnit::Control) + bringup::fieldCount(CalUnit::Sensor);
}

QString valueText(const std::optional<int> &value)
{
    return value ? QString::number(*value) : QString();
}

} // namespace

BringupWritePage::BringupWritePage(CalibrationExchange &exchange, QWidget *parent)
    : QWidget(parent), table_(new QTableWidget(calibrationRowCount(), 4, this)),
      write_(new QPushButton(tr("Write to the robot"), this)), status_(new QLabel(this)),
      savePath_(new QLineEdit(this)), save_(new QPushButton(tr("Save"), this)), loadPath_(new QLineEdit(this)),
      load_(new QPushButton(tr("Load"), this))
{
    table_->setHorizontalHeaderLabels({tr("Field"), tr("On the robot"), tr("Found"), tr("Read back")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    status_->setWordWrap(true);
    status_->setObjectName(QStringLiteral("bringupWriteStatus"));
    auto *browseSave = new QPushButton(tr("Browse..."), this);
    auto *browseLoad = new QPushButton(tr("Browse..."), this);

    auto *files = new QGridLayout;
    files->addWidget(new QLabel(tr("Calibration file"), this), 0, 0);
    files->addWidget(savePath_, 0, 1);
    files->addWidget(browseSave, 0, 2);
    files->addWidget(save_, 0, 3);
    files->addWidget(new QLabel(tr("Load a file"), this), 1, 0);
    files->addWidget(loadPath_, 1, 1);
    files->addWidget(browseLoad, 1, 2);
    files->addWidget(load_, 1, 3);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("The steps' results are written to the robot field by field; each write is "
                                    "read back, and the whole calibration is read again and compared."),
                                 this));
    layout->addWidget(table_, 1);
    layout->addWidget(write_);
    layout->addWidget(status_);
    layout->addLayout(files);

    connect(write_, &QPushButton::clicked, this, &BringupWritePage::writeRequested);
    connect(save_, &QPushButton::clicked, this, [this] { emit saveRequested(savePath_->text()); });
    connect(load_, &QPushButton::clicked, this, [this] { emit loadRequested(loadPath_->text()); });
    connect(browseSave, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the calibration"), savePath_->text(),
                                                          tr("Calibration files (*.calibration)"));
        if (!path.isEmpty())
            savePath_->setText(path);
    });
    connect(browseLoad, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load a calibration"), savePath_->text(),
                                                          tr("Calibration files (*.calibration);;All files (*)"));
        if (!path.isEmpty())
            loadPath_->setText(path);
    });
    connect(&exchange, &CalibrationExchange::progressed, this, [this, &exchange] {
        if (exchange.busy())
            write_->setEnabled(false);
    });
    connect(&exchange, &CalibrationExchange::finished, this, [this] { write_->setEnabled(true); });
}

void BringupWritePage::showCalibration(const bringup::CalibrationSet &robot, const bringup::CalibrationSet &found,
                                       const bringup::CalibrationSet &readBack)
{
    int row = 0;
    for (CalUnit unit : bringup::kCalUnits)
        for (int field = 1; field <= bringup::fieldCount(unit); ++field, ++row) {
            const QString name =
                QStringLiteral("%1.%2").arg(QLatin1String(bringup::calUnitName(unit)),
                                            QString::fromStdString(bringup::fieldName(unit, field)));
            const QString cells[] = {name, valueText(robot.value(unit, field)), valueText(found.value(unit, field)),
                                     valueText(readBack.value(unit, field))};
            for (int column = 0; column < 4; ++column) {
                auto *item = table_->item(row, column);
                if (!item)
                    table_->setItem(row, column, item = new QTableWidgetItem);
                item->setText(cells[column]);
            }
        }
}

void BringupWritePage::setSuggestedPath(const QString &path)
{
    if (savePath_->text().isEmpty())
        savePath_->setText(path);
}

} // namespace ronny::station
