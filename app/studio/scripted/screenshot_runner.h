#pragma once
// --screenshot-dir DIR: drives the real main window through a session: opens a sequence (the
// bundled example by default), decomposes it with a small K, selects the component with the
// largest support, sets a few weights, renders every view mode and grabs the main window to
// DIR/<mode>.png, the component view with log colours (DIR/component-log.png), the Drag tool in
// the edited pose with a pinned handle and one being dragged by mouse events (DIR/drag-tool.png,
// DIR/drag-tool-released.png, DIR/show-what-moved.png), the same gesture from the same pose at
// falloff 0.5 (DIR/drag-falloff-0.5.png, DIR/drag-falloff-0.5-released.png); then the compare
// window (DIR/compare.png) and the evaluation (DIR/evaluate.png).
#include <QObject>
#include <QPoint>
#include <functional>
#include <QString>
#include <QStringList>

namespace studio {

class MainWindow;

class ScreenshotRunner : public QObject {
    Q_OBJECT
public:
    ScreenshotRunner(MainWindow* window, const QString& directory, int components, int iterations, const QString& method,
                     QObject* parent = nullptr);
    // Starts with `folder` (empty: the example). Quits the application when done (exit code 0,
    // or 1 on any failure).
    void start(const QString& folder);
    QStringList written() const { return written_; }

private:
    void onSequenceOpened();
    void onResult();
    void shootModes(int index);
    void shootLogColours();
    void shootDrag();
    void dragGesture(QPoint pin, QPoint start, QPoint end, const QString& name, const std::function<void()>& then);
    void sendMouse(int type, Qt::MouseButton button, QPoint position);
    // Calls `then` once `condition` holds (polled), or fails after a minute.
    void whenReady(const std::function<bool()>& condition, const std::function<void()>& then, int polls = 0);
    void shootCompare();
    void shootEvaluation();
    bool save(QWidget* widget, const QString& name);
    void fail(const QString& message);
    void finish();

    MainWindow* window_;
    QString directory_;
    int components_;
    int iterations_;
    QString method_;
    QStringList written_;
    bool failed_ = false;
};

}  // namespace studio
