#include "station/bringup_dialog.hpp"

#include <QDateTime>
#include <QDir>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "link/decoded_batch.hpp"
#include "link/link.hpp"
#include "session/session.hpp"
#include "station/bringup_motion_steps.hpp"
#include "station/bringup_sensor_steps.hpp"
#include "station/bringup_switch_step.hpp"

namespace ronny::station {

namespace {

// The robot's calibration page: read it and say what the units run on.
QWidget *robotPage(QWidget *parent, QPushButton *read, QLabel *status)
{
    auto *page = new QWidget(parent);
    auto *layout = new QVBoxLayout(page);
    auto *intro = new QLabel(BringupDialog::tr("<b>Bring-up</b><p>Each step shows what to do, what the robot "
                                               "reports and whether the step passed. Steps may be done in any "
                                               "order or skipped: a skipped step leaves the robot's value. The "
                                               "last page writes the results to the robot, reads them back and "
                                               "saves them as a calibration file beside the recordings."),
                             page);
    intro->setWordWrap(true);
    status->setWordWrap(true);
    layout->addWidget(intro);
    layout->addWidget(read);
    layout->addWidget(status);
    layout->addStretch(1);
    return page;
}

QString blockStatusText(int status)
{
    return status == RONNY_CALIBRATION_OK ? BringupDialog::tr("stored")
                                          : BringupDialog::tr("%1, running on the defaults")
                                                .arg(QLatin1String(ronny_calibration_status_name(
                                                    static_cast<unsigned>(status))));
}

} // namespace

BringupDialog::BringupDialog(session::Session &session, QWidget *parent)
    : QDialog(parent), session_(session), context_{session, tally_, inUse_, found_}, exchange_(session),
      list_(new QListWidget(this)), pages_(new QStackedWidget(this)),
      read_(new QPushButton(tr("Read the robot's calibration"), this)), readStatus_(new QLabel(this)),
      writePage_(new BringupWritePage(exchange_, this))
{
    setWindowTitle(tr("Bring-up"));
    setModal(false);
    addPage(tr("The robot's calibration"), robotPage(this, read_, readStatus_));
    steps_ = {new IrIdentityStep(context_, this), new EncoderCrossingStep(context_, this),
              new DistanceStep(context_, this),   new RotationStep(context_, this),
              new CoastStep(context_, this),      new IrWallStep(context_, this),
              new TapeStep(context_, this),       new StartButtonStep(context_, this)};
    for (BringupStep *step : steps_) {
        addPage(step->title(), step);
        connect(step, &BringupStep::concluded, this, [this] {
            recomputeFound();
            showMarks();
        });
    }
    addPage(tr("Write and save"), writePage_);

    auto *back = new QPushButton(tr("Back"), this);
    auto *next = new QPushButton(tr("Next"), this);
    auto *close = new QPushButton(tr("Close"), this);
    auto *buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(back);
    buttons->addWidget(next);
    buttons->addWidget(close);
    auto *row = new QHBoxLayout;
    list_->setMaximumWidth(240);
    row->addWidget(list_);
    row->addWidget(pages_, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(row, 1);
    layout->addLayout(buttons);

    QListWidget *list = list_;
    connect(list_, &QListWidget::currentRowChanged, pages_, &QStackedWidget::setCurrentIndex);
    connect(back, &QPushButton::clicked, list_, [list] { list->setCurrentRow(qMax(0, list->currentRow() - 1)); });
    connect(next, &QPushButton::clicked, list_,
            [list] { list->setCurrentRow(qMin(list->count() - 1, list->currentRow() + 1)); });
    connect(close, &QPushButton::clicked, this, &QDialog::close);
    connect(read_, &QPushButton::clicked, this, &BringupDialog::readRobot);
    connect(&exchange_, &CalibrationExchange::finished, this, &BringupDialog::onExchangeFinished);
    connect(&exchange_, &CalibrationExchange::progressed, this, [this] {
        const QString progress = tr("%1 of %2 fields...").arg(exchange_.done()).arg(exchange_.total());
        (writing_ ? writePage_->status() : readStatus_)->setText(progress);
    });
    connect(writePage_, &BringupWritePage::writeRequested, this, &BringupDialog::writeFound);
    connect(writePage_, &BringupWritePage::saveRequested, this, &BringupDialog::saveCalibration);
    connect(writePage_, &BringupWritePage::loadRequested, this, &BringupDialog::loadCalibration);
    connect(&session_, &session::Session::linkChanged, this, &BringupDialog::followLink);
    followLink(session_.link());
    list_->setCurrentRow(0);
    writePage_->setSuggestedPath(suggestedPath());
    resize(900, 560);
}

void BringupDialog::addPage(const QString &title, QWidget *page)
{
    list_->addItem(title);
    pages_->addWidget(page);
}

void BringupDialog::showEvent(QShowEvent *event)
{
    QDialog::showEvent(event);
    if (inUse_.empty() && !exchange_.busy() && session_.canSend())
        readRobot();
}

void BringupDialog::readRobot()
{
    if (exchange_.busy())
        return;
    writing_ = false;
    readStatus_->setText(tr("Reading..."));
    exchange_.read();
}

void BringupDialog::followLink(link::Link *link)
{
    if (link_)
        disconnect(link_, nullptr, this, nullptr);
    link_ = link;
    if (link_)
        connect(link_, &link::Link::batchDecoded, this, &BringupDialog::onBatch);
}

void BringupDialog::onBatch(const link::DecodedBatch &batch)
{
    for (const auto &timed : batch.events) {
        if (timed.event.isError)
            continue;
        const bool sent = timed.direction == recording::Direction::Sent;
        tally_.onMessage(timed.event.message, timed.timeUs, sent);
        for (BringupStep *step : steps_)
            step->onMessage(timed.event.message, timed.timeUs, sent);
    }
    for (BringupStep *step : steps_)
        step->refresh();
}

// What the steps found: a loaded file first, each passed step on top.
void BringupDialog::recomputeFound()
{
    found_ = loaded_;
    for (const BringupStep *step : steps_)
        if (step->passed())
            step->outcome()->applyTo(found_);
    writePage_->showCalibration(inUse_, found_, readBack_);
}

void BringupDialog::showMarks()
{
    for (size_t index = 0; index < steps_.size(); ++index) {
        const BringupStep *step = steps_[index];
        const QString mark = !step->outcome() ? QString() : step->passed() ? QStringLiteral("\u2713 ")
                                                                           : QStringLiteral("\u2717 ");
        list_->item(static_cast<int>(index) + 1)->setText(mark + step->title());
    }
}

void BringupDialog::writeFound()
{
    if (found_.empty()) {
        writePage_->status()->setText(tr("Nothing to write: no step has passed and no file is loaded."));
        return;
    }
    if (!session_.canSend()) {
        writePage_->status()->setText(tr("Not connected to a robot."));
        return;
    }
    writing_ = true;
    writePage_->status()->setText(tr("Writing..."));
    exchange_.write(found_);
}

void BringupDialog::onExchangeFinished()
{
    const bool wasWrite = writing_;
    writing_ = false;
    if (!exchange_.readComplete()) {
        (wasWrite ? writePage_->status() : readStatus_)
            ->setText(tr("<b>Failed:</b> %1").arg(exchange_.failure().toHtmlEscaped()));
        return;
    }
    if (!wasWrite) {
        inUse_ = exchange_.robotCalibration();
        readStatus_->setText(tr("Read: the control unit's block is %1, the sensor unit's %2.")
                                 .arg(blockStatusText(exchange_.blockStatus(bringup::CalUnit::Control)),
                                      blockStatusText(exchange_.blockStatus(bringup::CalUnit::Sensor))));
        writePage_->showCalibration(inUse_, found_, readBack_);
        return;
    }
    readBack_ = exchange_.robotCalibration();
    inUse_ = readBack_;
    writePage_->showCalibration(inUse_, found_, readBack_);
    if (!exchange_.mismatches().empty()) {
        QStringList lines;
        for (const auto &mismatch : exchange_.mismatches())
            lines << QString::fromStdString(bringup::describe(mismatch)).toHtmlEscaped();
        writePage_->status()->setText(tr("<b>The robot holds other values:</b><br>%1").arg(lines.join(QStringLiteral("<br>"))));
        return;
    }
    writePage_->status()->setText(tr("<b>Written and read back:</b> the robot holds every value found."));
    saveCalibration(writePage_->savePath()->text());
}

QString BringupDialog::suggestedPath() const
{
    const QString folder = session_.recordingDirectory().isEmpty() ? QDir::homePath() : session_.recordingDirectory();
    return QDir(folder).filePath(
        QStringLiteral("robot-%1.calibration").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
}

void BringupDialog::saveCalibration(const QString &path)
{
    if (path.isEmpty()) {
        writePage_->status()->setText(tr("Enter a file name to save the calibration."));
        return;
    }
    // The whole calibration: the robot's values with what was found on top.
    bringup::CalibrationFile file;
    file.values = inUse_;
    for (bringup::CalUnit unit : bringup::kCalUnits)
        for (int field = 1; field <= bringup::fieldCount(unit); ++field)
            if (const auto value = found_.value(unit, field))
                file.values.set(unit, field, *value);
    std::string why;
    const QString before = writePage_->status()->text();
    if (!bringup::writeCalibrationFile(path.toStdString(), file, &why)) {
        writePage_->status()->setText(tr("<b>Not saved:</b> %1").arg(QString::fromStdString(why).toHtmlEscaped()));
        return;
    }
    writePage_->status()->setText(
        (before.isEmpty() ? QString() : before + QStringLiteral("<br>")) +
        tr("Saved as %1.").arg(QDir::toNativeSeparators(path).toHtmlEscaped()));
}

void BringupDialog::loadCalibration(const QString &path)
{
    const auto read = bringup::readCalibrationFile(path.toStdString());
    if (!read.file) {
        QStringList lines;
        for (const auto &problem : read.problems)
            lines << QString::fromStdString(bringup::describe(problem, path.toStdString())).toHtmlEscaped();
        writePage_->status()->setText(tr("<b>Not loaded:</b><br>%1").arg(lines.join(QStringLiteral("<br>"))));
        return;
    }
    loaded_ = read.file->values;
    recomputeFound();
    writePage_->status()->setText(tr("Loaded %1: write it to the robot with the button above.")
                                      .arg(QDir::toNativeSeparators(path).toHtmlEscaped()));
}

} // namespace ronny::station
