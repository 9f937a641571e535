#pragma once
// Tooltips wrapped to a readable width: every plain-text tooltip of the application (a widget's,
// an action's on its tool button, an item view cell's) is shown broken into lines of at most
// kToolTipLineLength characters (a longer word stays whole), instead of one line across the screen.
#include <QObject>
#include <QString>

namespace studio {

constexpr int kToolTipLineLength = 60;

// `text` broken at spaces into lines of at most `width` characters; rich text is returned as is.
QString wrapToolTip(const QString& text, int width = kToolTipLineLength);

class ToolTipWrapper : public QObject {
    Q_OBJECT
public:
    // Installs one wrapper on the application (again: nothing more).
    static void install();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    using QObject::QObject;
};

}  // namespace studio
