#include "widgets/connection_bar.hpp"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QIntValidator>
#include <QLineEdit>
#include <QSignalBlocker>

namespace ronny::widgets {

namespace {
const QList<qint32> kCommonBauds = {9600, 19200, 38400, 57600, 115200, 230400};
}

ConnectionBar::ConnectionBar(QWidget *parent)
    : QWidget(parent), port_(new QComboBox(this)), baud_(new QComboBox(this)),
      dialect_(new QComboBox(this)), open_(new QPushButton(tr("Open"), this)), close_(new QPushButton(tr("Close"), this)),
      status_(new SummaryLabel(1, this)), baudLabel_(new QLabel(tr("Baud:"), this)),
      dialectLabel_(new QLabel(tr("Dialect:"), this))
{
    port_->setEditable(true);
    port_->setInsertPolicy(QComboBox::NoInsert);
    port_->lineEdit()->setPlaceholderText(tr("port, e.g. /dev/rfcomm0 or /dev/pts/3"));
    port_->setToolTip(tr("Choose a listed port or type any path (pseudo-terminals are not listed)."));
    baud_->setEditable(true);
    for (qint32 baud : kCommonBauds) {
        baud_->addItem(QString::number(baud));
    }
    baud_->setValidator(new QIntValidator(1, 4000000, baud_));
    dialect_->addItem(tr("standard"), static_cast<int>(RONNY_DIALECT_STANDARD));
    dialect_->addItem(tr("2015 robot"), static_cast<int>(RONNY_DIALECT_2015));
    dialect_->setToolTip(tr("The protocol the robot speaks: standard, or that of the original 2015 robot "
                            "(docs/protocol.md). Remembered for each port."));
    port_->setMinimumContentsLength(16);
    // One line, however tall the row: the rest of a long message is in the
    // tooltip and the banner's Details.
    status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);

    auto *layout = new QGridLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(new QLabel(tr("Robot:"), this), 0, 0);
    auto *portRow = new QHBoxLayout;
    portRow->addWidget(port_, 1);
    portRow->addWidget(open_);
    portRow->addWidget(close_);
    layout->addLayout(portRow, 0, 1);
    layout->addWidget(baudLabel_, 1, 0);
    auto *statusRow = new QHBoxLayout;
    statusRow->addWidget(baud_);
    statusRow->addWidget(dialectLabel_);
    statusRow->addWidget(dialect_);
    statusRow->addWidget(status_, 1);
    layout->addLayout(statusRow, 1, 1);
    layout->setColumnStretch(1, 1);

    connect(open_, &QPushButton::clicked, this, &ConnectionBar::requestOpen);
    connect(port_->lineEdit(), &QLineEdit::returnPressed, this, &ConnectionBar::requestOpen);
    connect(close_, &QPushButton::clicked, this, &ConnectionBar::closeRequested);
    connect(port_, &QComboBox::currentTextChanged, this, [this](const QString &text) {
        // The simulated robot speaks the standard dialect alone.
        dialect_->setEnabled(text.trimmed() != simulatorEntry());
        emit portTextChanged(text.trimmed());
    });
    setPorts({});
    showState(link::LinkState::Closed, tr("Not connected."));
}

void ConnectionBar::setSecondRowShown(bool shown)
{
    const QList<QWidget *> secondRow = {baudLabel_, baud_, dialectLabel_, dialect_, status_};
    for (QWidget *widget : secondRow) {
        widget->setVisible(shown);
    }
}

QString ConnectionBar::simulatorEntry() { return tr("Simulated robot"); }

void ConnectionBar::setPorts(const QStringList &ports)
{
    systemPorts_ = ports;
    fillPortList();
}

void ConnectionBar::setRememberedPorts(const QStringList &ports)
{
    rememberedPorts_ = ports;
    fillPortList();
}

void ConnectionBar::fillPortList()
{
    // Keep what the user typed while the list under it changes.
    const QString current = portText();
    const QSignalBlocker quiet(port_);
    port_->clear();
    port_->addItem(simulatorEntry());
    port_->addItems(systemPorts_);
    for (const QString &port : std::as_const(rememberedPorts_)) {
        if (!systemPorts_.contains(port)) {
            port_->addItem(port);
        }
    }
    port_->setEditText(current);
}

ronny_dialect ConnectionBar::dialect() const { return static_cast<ronny_dialect>(dialect_->currentData().toInt()); }

void ConnectionBar::setDialect(ronny_dialect dialect)
{
    dialect_->setCurrentIndex(dialect_->findData(static_cast<int>(dialect)));
}

void ConnectionBar::setPortText(const QString &text) { port_->setEditText(text); }

void ConnectionBar::setBaud(qint32 baud) { baud_->setEditText(QString::number(baud)); }

QString ConnectionBar::portText() const { return port_->currentText().trimmed(); }

qint32 ConnectionBar::baud() const
{
    bool ok = false;
    const int value = baud_->currentText().trimmed().toInt(&ok);
    return ok && value > 0 ? value : 0;
}

void ConnectionBar::requestOpen()
{
    if (portText().isEmpty()) {
        status_->setFullText(tr("Choose a port or type its path first."));
        return;
    }
    if (baud() == 0) {
        status_->setFullText(tr("The baud rate must be a positive whole number (the robot uses 115200)."));
        return;
    }
    emit openRequested(portText(), baud());
}

void ConnectionBar::showState(link::LinkState state, const QString &text)
{
    status_->setFullText(text);
    const bool active = state == link::LinkState::Open || state == link::LinkState::Opening || state == link::LinkState::Lost;
    open_->setEnabled(!active);
    close_->setEnabled(active);
}

} // namespace ronny::widgets
