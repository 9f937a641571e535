#pragma once
// Spin boxes and combo boxes that turn only when the user means it: under the mouse wheel they
// change their value only once they have focus (a click or Tab gives it); otherwise the wheel
// goes on to what holds them, so scrolling a dock scrolls it instead of silently changing a
// setting on the way.
#include <QObject>

class QWidget;

namespace studio {

class WheelGuard : public QObject {
    Q_OBJECT
public:
    // Guards every QAbstractSpinBox and QComboBox inside `root` (present now) and gives each
    // Qt::StrongFocus (no focus from the wheel). The guard is a child of `root`.
    static void install(QWidget* root);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    using QObject::QObject;
};

}  // namespace studio
