#pragma once
// Lets the window's shortcuts reach it from any dock widget. A focused text field claims some
// keys before the window's shortcuts see them (Qt's ShortcutOverride): a spin box claims Ctrl+Z,
// Ctrl+Shift+Z and Space for its text, so with focus in K, Ctrl+Z did nothing. Here a spin box
// never keeps them (its value changes are the window's undo steps, Space is no number), and a
// plain line edit keeps undo and redo only while it has text changes of its own to undo or redo.
// Installed on the application; it acts on the widgets of its window only.
#include <QObject>

class QWidget;

namespace studio {

class ShortcutRouter : public QObject {
    Q_OBJECT
public:
    explicit ShortcutRouter(QWidget* window);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* window_;
};

}  // namespace studio
