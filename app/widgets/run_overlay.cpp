#include "widgets/run_overlay.hpp"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QVBoxLayout>
#include <fstream>

#include "runscore/overlay_csv.hpp"
#include "runscore/score_text.hpp"
#include "widgets/off_thread.hpp"
#include "widgets/session_note.hpp"

namespace ronny::widgets {

struct RunOverlay::Read {
    QString path;
    QString note; // its first line
    std::shared_ptr<const runscore::RunTrace> trace;
    QString problem;
};

namespace {
QString firstLine(const QString &text)
{
    const QString line = text.section(u'\n', 0, 0).trimmed();
    return line.size() > 40 ? line.left(39) + QChar(0x2026) : line;
}
} // namespace

RunOverlay::RunOverlay(QWidget *parent)
    : QWidget(parent, Qt::Window), plot_(new RunOverlayPlot(this)), sensor_(new QComboBox(this)),
      savePng_(new QPushButton(tr("Save PNG..."), this)), saveCsv_(new QPushButton(tr("Save CSV..."), this)),
      legend_(new QLabel(this)), message_(new QLabel(this))
{
    setWindowTitle(tr("Runs side by side"));
    for (unsigned sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        sensor_->addItem(QString::fromLatin1(ronny_ir_sensor_name(sensor)).replace(u'_', u' '));
    }
    sensor_->setCurrentIndex(RONNY_IR_LEFT_FRONT);
    legend_->setTextFormat(Qt::RichText);
    legend_->setWordWrap(true);
    legend_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setWordWrap(true);
    auto *controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("IR sensor:"), this));
    controls->addWidget(sensor_);
    controls->addStretch(1);
    controls->addWidget(savePng_);
    controls->addWidget(saveCsv_);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(plot_, 1);
    layout->addWidget(legend_);
    layout->addLayout(controls);
    layout->addWidget(message_);
    savePng_->setEnabled(false);
    saveCsv_->setEnabled(false);
    connect(sensor_, &QComboBox::currentIndexChanged, plot_, &RunOverlayPlot::setSensor);
    connect(savePng_, &QPushButton::clicked, this, [this] { chooseFile(true); });
    connect(saveCsv_, &QPushButton::clicked, this, [this] { chooseFile(false); });
    resize(960, 640);
}

QString RunOverlay::legendText(const QString &name, const runscore::RunTrace &trace)
{
    QStringList parts{name};
    parts << (trace.gains ? QString::fromStdString(runscore::describe(*trace.gains)) : tr("settings not reported"));
    if (trace.gainsChanged) {
        parts.last() += tr(" (changed during the run)");
    }
    parts << QString::fromStdString(runscore::describeRun(trace.score));
    if (!trace.startUs) {
        parts << tr("no start button seen: aligned at its first reading");
    }
    if (trace.cut) {
        parts << tr("cut after %1 readings").arg(runscore::TraceBuilder::kMaxPoints);
    }
    return parts.join(QStringLiteral(" \u00b7 "));
}

void RunOverlay::showRuns(const QStringList &paths)
{
    const quint64 generation = ++generation_;
    message_->setText(tr("Reading %n recording(s)...", nullptr, static_cast<int>(paths.size())));
    const QStringList chosen = paths.mid(0, RunOverlayPlot::kMaxRuns);
    readOffThread<QList<Read>>(
        this,
        [chosen] {
            QList<Read> runs;
            for (const QString &path : chosen) {
                Read run;
                run.path = path;
                std::string problem;
                run.trace = std::make_shared<const runscore::RunTrace>(
                    runscore::traceOfRecording(path.toStdString(), &problem));
                if (!run.trace->points.empty() || problem.empty()) {
                    problem.clear(); // damage after some readings: what came before is shown
                }
                run.problem = QString::fromStdString(problem);
                run.note = firstLine(readNote(path).text);
                runs << run;
            }
            return runs;
        },
        [this, generation, dropped = paths.size() - chosen.size()](const QList<Read> &runs) {
            if (generation != generation_) {
                return; // a newer choice is being read
            }
            showRead(runs);
            if (dropped > 0) {
                message_->setText(message_->text() + tr(" %n more not shown: %1 runs at most side by side.", nullptr,
                                                        static_cast<int>(dropped)).arg(RunOverlayPlot::kMaxRuns));
            }
            emit loaded();
        });
}

void RunOverlay::showRead(const QList<Read> &runs)
{
    QList<OverlayRun> shown;
    QStringList problems;
    QStringList legend;
    names_.clear();
    for (const Read &run : runs) {
        const QString name = QFileInfo(run.path).fileName();
        if (!run.problem.isEmpty()) {
            problems << tr("%1: %2").arg(name, run.problem);
            continue;
        }
        const QColor colour = RunOverlayPlot::runColour(static_cast<int>(shown.size()), palette());
        const QString label = legendText(run.note.isEmpty() ? name : tr("%1 (%2)").arg(name, run.note), *run.trace);
        shown << OverlayRun{label, colour, run.trace};
        names_ << name;
        legend << QStringLiteral("<span style=\"color:%1\">&#9632;</span> %2").arg(colour.name(), label.toHtmlEscaped());
    }
    plot_->setRuns(shown);
    plot_->setSensor(sensor_->currentIndex());
    legend_->setText(legend.join(QStringLiteral("<br>")));
    savePng_->setEnabled(!shown.isEmpty());
    saveCsv_->setEnabled(!shown.isEmpty());
    message_->setText(problems.isEmpty() ? QString() : tr("Not shown: %1").arg(problems.join(QStringLiteral("; "))));
}

QStringList RunOverlay::legend() const
{
    QStringList lines;
    for (const OverlayRun &run : plot_->runs()) {
        lines << run.label;
    }
    return lines;
}

bool RunOverlay::exportPng(const QString &path, QString *error)
{
    if (!plot_->exportImage().save(path, "PNG")) {
        if (error) {
            *error = tr("cannot write the image %1").arg(QDir::toNativeSeparators(path));
        }
        return false;
    }
    return true;
}

bool RunOverlay::exportCsv(const QString &path, QString *error) const
{
    std::vector<runscore::NamedTrace> runs;
    for (qsizetype i = 0; i < plot_->runs().size(); ++i) {
        runs.push_back({names_.value(i).toStdString(), plot_->runs()[i].trace.get()});
    }
    std::ofstream out(path.toStdString(), std::ios::binary | std::ios::trunc);
    if (!out || !runscore::writeOverlayCsv(out, runs)) {
        if (error) {
            *error = tr("cannot write %1").arg(QDir::toNativeSeparators(path));
        }
        return false;
    }
    return true;
}

void RunOverlay::chooseFile(bool png)
{
    const QString path = QFileDialog::getSaveFileName(
        this, png ? tr("Save the runs as an image") : tr("Save the runs as CSV"),
        png ? QStringLiteral("runs.png") : QStringLiteral("runs.csv"),
        png ? tr("PNG images (*.png)") : tr("CSV files (*.csv)"));
    if (path.isEmpty()) {
        return;
    }
    QString error;
    const bool saved = png ? exportPng(path, &error) : exportCsv(path, &error);
    message_->setText(saved ? tr("Saved %1.").arg(QDir::toNativeSeparators(path)) : error);
}

} // namespace ronny::widgets
