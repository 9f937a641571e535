#include "window/shortcut_router.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QWidget>

namespace studio {

namespace {

// The spin box that `widget` is or belongs to (its line edit), else null.
QAbstractSpinBox* spinBoxOf(QWidget* widget) {
    for (QWidget* w = widget; w && !w->isWindow(); w = w->parentWidget())
        if (auto* spin = qobject_cast<QAbstractSpinBox*>(w)) return spin;
    return nullptr;
}

}  // namespace

ShortcutRouter::ShortcutRouter(QWidget* window) : QObject(window), window_(window) { qApp->installEventFilter(this); }

bool ShortcutRouter::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::ShortcutOverride) return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || widget->window() != window_) return false;
    const auto* key = static_cast<QKeyEvent*>(event);
    const bool undo = key->matches(QKeySequence::Undo);
    const bool redo = key->matches(QKeySequence::Redo);
    const bool space = key->key() == Qt::Key_Space && key->modifiers() == Qt::NoModifier;
    bool toWindow = false;
    if (spinBoxOf(widget)) {
        toWindow = undo || redo || space;
    } else if (auto* edit = qobject_cast<QLineEdit*>(widget)) {
        toWindow = (undo && !edit->isUndoAvailable()) || (redo && !edit->isRedoAvailable());
    }
    if (!toWindow) return false;
    event->ignore();  // not claimed: the window's shortcut takes the key
    return true;
}

}  // namespace studio
