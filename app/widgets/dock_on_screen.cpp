#include "widgets/dock_on_screen.hpp"

#include <QApplication>
#include <QDockWidget>
#include <QGuiApplication>
#include <QScreen>
#include <QTimer>
#include <algorithm>

namespace ronny::widgets {

QRect fittedInto(const QRect &window, const QRect &screen)
{
    QRect fitted(window.topLeft(), window.size().boundedTo(screen.size()));
    fitted.moveLeft(std::clamp(fitted.left(), screen.left(), screen.right() - fitted.width() + 1));
    fitted.moveTop(std::clamp(fitted.top(), screen.top(), screen.bottom() - fitted.height() + 1));
    return fitted;
}

namespace {
void bringBack(QDockWidget *dock)
{
    if (!dock->isFloating() || !dock->isVisible()) {
        return;
    }
    QScreen *screen = QGuiApplication::screenAt(dock->frameGeometry().center());
    if (!screen) {
        screen = dock->parentWidget() ? dock->parentWidget()->screen() : QGuiApplication::primaryScreen();
    }
    if (screen) {
        const QRect frame = dock->frameGeometry();
        const QRect fitted = fittedInto(frame, screen->availableGeometry());
        if (fitted != frame) {
            dock->resize(dock->size() - (frame.size() - fitted.size()));
            dock->move(fitted.topLeft());
        }
    }
    dock->raise();
    dock->activateWindow();
}
} // namespace

void keepDockOnScreen(QDockWidget *dock)
{
    // Later, not now: the window manager places a newly floated dock after
    // this signal, and would undo a move made during it.
    QObject::connect(dock, &QDockWidget::topLevelChanged, dock, [dock](bool floating) {
        if (floating) {
            QTimer::singleShot(0, dock, [dock] { bringBack(dock); });
        }
    });
    QObject::connect(dock->toggleViewAction(), &QAction::toggled, dock, [dock](bool shown) {
        if (shown) {
            QTimer::singleShot(0, dock, [dock] { bringBack(dock); });
        }
    });
    QObject::connect(qApp, &QApplication::focusChanged, dock, [dock](QWidget *, QWidget *now) {
        if (now && dock->isAncestorOf(now) && !dock->isFloating() && dock->visibleRegion().isEmpty()) {
            dock->raise(); // behind another tab: bring it to the front
        }
    });
    bringBack(dock);
}

} // namespace ronny::widgets
