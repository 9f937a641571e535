#include "docks/wheel_guard.h"

#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QCoreApplication>
#include <QComboBox>
#include <QEvent>
#include <QWheelEvent>
#include <QWidget>

namespace studio {

void WheelGuard::install(QWidget* root) {
    auto* guard = new WheelGuard(root);
    const auto guardOne = [guard](QWidget* w) {
        w->setFocusPolicy(Qt::StrongFocus);
        w->installEventFilter(guard);
    };
    for (QAbstractSpinBox* box : root->findChildren<QAbstractSpinBox*>()) guardOne(box);
    for (QComboBox* box : root->findChildren<QComboBox*>()) guardOne(box);
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::Wheel) return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || widget->hasFocus()) return false;
    // The scroll area that holds the widget scrolls instead (QApplication would pass an ignored
    // wheel event up the parents only when it came from the window system: sent ones too go there).
    QWidget* holder = widget->parentWidget();
    while (holder && !qobject_cast<QAbstractScrollArea*>(holder)) holder = holder->parentWidget();
    if (auto* area = qobject_cast<QAbstractScrollArea*>(holder)) {
        const auto* wheel = static_cast<QWheelEvent*>(event);
        QWheelEvent copy(area->viewport()->mapFromGlobal(wheel->globalPosition()), wheel->globalPosition(), wheel->pixelDelta(),
                         wheel->angleDelta(), wheel->buttons(), wheel->modifiers(), wheel->phase(), wheel->inverted(),
                         wheel->source());
        QCoreApplication::sendEvent(area->viewport(), &copy);
        return true;
    }
    event->ignore();  // nothing scrolls here: the value stays, the parents may take it
    return true;
}

}  // namespace studio
