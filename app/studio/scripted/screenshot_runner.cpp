#include "scripted/screenshot_runner.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDir>
#include <QImage>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPixmap>
#include <QSet>
#include <QSpinBox>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "jobs/background_job.h"
#include "window/compare_window.h"
#include "window/edit_actions.h"
#include "docks/component_dock.h"
#include "jobs/decomposition_job.h"
#include "document/document.h"
#include "editing/drag_tool.h"
#include "window/evaluation_window.h"
#include "window/main_window.h"
#include "docks/settings_dock.h"
#include "view/vtk_view_widget.h"

namespace studio {

namespace {

constexpr int kSettleMs = 400;  // time for repaints before a grab

int distinctColours(const QImage& image) {
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

}  // namespace

ScreenshotRunner::ScreenshotRunner(MainWindow* window, const QString& directory, int components, int iterations,
                                   const QString& method, QObject* parent)
    : QObject(parent), window_(window), directory_(directory), components_(components), iterations_(iterations), method_(method) {}

void ScreenshotRunner::start(const QString& folder) {
    if (!QDir().mkpath(directory_)) {
        fail(QStringLiteral("cannot create %1").arg(directory_));
        return;
    }
    window_->setErrorDialogsEnabled(false);
    connect(window_, &MainWindow::errorReported, this, [this](const QString& title, const QString& message) {
        fail(title + QStringLiteral(": ") + message);
    });
    connect(window_, &MainWindow::sequenceOpened, this, &ScreenshotRunner::onSequenceOpened, Qt::QueuedConnection);
    // Safety net: a session that hangs fails instead of blocking a script forever.
    QTimer::singleShot(20 * 60 * 1000, this, [this]() { fail(QStringLiteral("timed out")); });
    window_->resize(1280, 800);  // a small laptop's screen: what must fit does
    window_->show();
    if (folder.isEmpty()) {
        window_->openExample();
    } else {
        window_->openPath(folder);
    }
}

void ScreenshotRunner::onSequenceOpened() {
    SettingsDock* settings = window_->settingsDock();
    settings->methodBox()->setCurrentIndex(method_ == QLatin1String("vertex") ? 1 : 0);
    settings->componentsBox()->setValue(components_);
    settings->iterationsBox()->setValue(iterations_);
    window_->setViewMode(ViewMode::Original);
    window_->setFrame(window_->scene()->frameCount() / 2);
    QTimer::singleShot(kSettleMs, this, [this]() {
        save(window_, QStringLiteral("original-before-decomposition"));
        connect(window_->decompositionJob(), &DecompositionJob::resultReady, this, &ScreenshotRunner::onResult, Qt::QueuedConnection);
        connect(window_->decompositionJob(), &BackgroundJob::cancelled, this, [this]() { fail(QStringLiteral("decomposition cancelled")); });
        window_->startDecomposition();
    });
}

void ScreenshotRunner::onResult() {
    const ResultBundle& result = *window_->document()->result();
    // Components by decreasing support: the largest is selected, the next two join the edit.
    std::vector<int> order(static_cast<size_t>(result.componentCount()));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return result.supportShare[static_cast<size_t>(a)] > result.supportShare[static_cast<size_t>(b)]; });
    Document* document = window_->document();
    for (size_t i = 0; i < std::min<size_t>(3, order.size()); ++i) document->setWeight(order[i], i == 0 ? 1.0 : 0.8);
    ComponentDock* dock = window_->componentDock();
    dock->selectComponent(order.front());
    window_->setFrame(window_->scene()->frameCount() / 2);
    QTimer::singleShot(kSettleMs, this, [this]() { shootModes(0); });
}

void ScreenshotRunner::shootModes(int index) {
    if (failed_) return;
    if (index >= kViewModeCount) {
        shootLogColours();
        return;
    }
    const ViewMode mode = static_cast<ViewMode>(index);
    window_->setViewMode(mode);
    QTimer::singleShot(kSettleMs, this, [this, index, mode]() {
        if (window_->scene()->mode() != mode) {
            fail(QStringLiteral("view mode %1 is not available").arg(viewModeKey(mode)));
            return;
        }
        if (!save(window_, viewModeKey(mode))) return;
        shootModes(index + 1);
    });
}

// The component view with the dock's log colour scale (small magnitudes visible).
void ScreenshotRunner::shootLogColours() {
    window_->componentDock()->logColoursBox()->setChecked(true);
    window_->setViewMode(ViewMode::Component);
    QTimer::singleShot(kSettleMs, this, [this]() {
        if (!save(window_, QStringLiteral("component-log"))) return;
        window_->componentDock()->logColoursBox()->setChecked(false);
        shootDrag();
    });
}

void ScreenshotRunner::sendMouse(int type, Qt::MouseButton button, QPoint position) {
    VtkViewWidget* view = window_->view();
    const Qt::MouseButtons buttons = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::MouseButtons(button);
    QMouseEvent event(static_cast<QEvent::Type>(type), QPointF(position), QPointF(view->mapToGlobal(position)),
                      type == QEvent::MouseMove ? Qt::NoButton : button, buttons, Qt::NoModifier);
    QApplication::sendEvent(view, &event);
}

void ScreenshotRunner::whenReady(const std::function<bool()>& condition, const std::function<void()>& then, int polls) {
    if (failed_) return;
    if (condition()) {
        QTimer::singleShot(kSettleMs, this, then);
        return;
    }
    if (polls > 1200) {
        fail(QStringLiteral("the drag's solves did not finish"));
        return;
    }
    QTimer::singleShot(50, this, [this, condition, then, polls]() { whenReady(condition, then, polls + 1); });
}

// The Drag tool with real mouse events on the view: a click pins the vertex that moves least
// towards a quarter of the sequence's pose, then the vertex that moves most on screen is pressed
// and dragged a good part of the way to its place in that pose. Shot while held and after, at
// the toolbar's falloff (the default), then the same gesture from the same pose at falloff 0.5.
void ScreenshotRunner::shootDrag() {
    window_->setViewMode(ViewMode::EditedPose);
    window_->dragToolAction()->setChecked(true);
    QTimer::singleShot(kSettleMs, this, [this]() {
        VtkViewWidget* view = window_->view();
        const ResultBundle& result = *window_->document()->result();
        const sdg::Positions shown = window_->scene()->shownPositions();
        const int frame = result.frameCount() / 4;
        const sdg::Positions goal = result.poses->pose(result.decomposition->solution.weights.row(frame).transpose());
        const QRectF inside = QRectF(view->rect()).adjusted(40, 40, -40, -40);
        int moving = -1, still = -1;
        double most = 0, least = 0;
        QPointF from, to, pin;
        for (int v = 0; v < shown.rows(); ++v) {
            const QPointF a = view->project(shown.row(v).transpose()), b = view->project(goal.row(v).transpose());
            if (!inside.contains(a) || !inside.contains(b)) continue;
            const QPointF d = b - a;
            const double pixels = std::hypot(d.x(), d.y());
            if (pixels > most && view->pickVertex(QPointF(a.toPoint())) == v) moving = v, most = pixels, from = a, to = b;
        }
        for (int v = 0; v < shown.rows() && moving >= 0; ++v) {
            const QPointF a = view->project(shown.row(v).transpose());
            const QPointF d = a - from;
            const double motion = (goal.row(v) - shown.row(v)).norm();
            if (!inside.contains(a) || std::hypot(d.x(), d.y()) < 150) continue;
            if ((still < 0 || motion < least) && view->pickVertex(QPointF(a.toPoint())) == v) still = v, least = motion, pin = a;
        }
        if (moving < 0 || still < 0) {
            fail(QStringLiteral("no vertex to drag in the edited pose"));
            return;
        }
        const sdg::EditedPose before = window_->document()->editedPose();
        const QPoint start = from.toPoint(), end = (from + 0.8 * (to - from)).toPoint();
        dragGesture(pin.toPoint(), start, end, QStringLiteral("drag-tool"), [this, before, pin, start, end]() {
            // The same pose coloured by how far each vertex moved from the rest.
            window_->componentDock()->showMotionBox()->setChecked(true);
            QCoreApplication::processEvents();
            if (!save(window_, QStringLiteral("show-what-moved"))) return;
            window_->componentDock()->showMotionBox()->setChecked(false);
            // Again from the pose before, with a wide falloff: where the issue saw a bulge.
            window_->editActions()->clearHandles()->trigger();
            window_->document()->setEditedPose(before);
            QDoubleSpinBox* falloff = window_->editActions()->falloffBox();
            const double shown = falloff->value();
            falloff->setValue(0.5);
            QTimer::singleShot(kSettleMs, this, [this, pin, start, end, falloff, shown]() {
                dragGesture(pin.toPoint(), start, end, QStringLiteral("drag-falloff-0.5"), [this, falloff, shown]() {
                    falloff->setValue(shown);
                    window_->dragToolAction()->setChecked(false);
                    shootCompare();
                });
            });
        });
    });
}

// A click that pins `pin`, then a press at `start` dragged to `end` in ten moves: NAME.png while
// held, NAME-released.png after the release, then `then`.
void ScreenshotRunner::dragGesture(QPoint pin, QPoint start, QPoint end, const QString& name, const std::function<void()>& then) {
    sendMouse(QEvent::MouseButtonPress, Qt::LeftButton, pin);
    sendMouse(QEvent::MouseButtonRelease, Qt::LeftButton, pin);
    sendMouse(QEvent::MouseButtonPress, Qt::LeftButton, start);
    for (int i = 1; i <= 10; ++i) {
        sendMouse(QEvent::MouseMove, Qt::LeftButton, start + (end - start) * i / 10);
        QCoreApplication::processEvents();
    }
    DragTool* tool = window_->dragTool();
    whenReady([tool]() { return !tool->isSolving(); }, [this, end, tool, name, then]() {
        if (!save(window_, name)) return;
        sendMouse(QEvent::MouseButtonRelease, Qt::LeftButton, end);
        whenReady([tool]() { return !tool->isBusy(); }, [this, name, then]() {
            if (!save(window_, name + QStringLiteral("-released"))) return;
            then();
        });
    });
}

void ScreenshotRunner::shootCompare() {
    window_->showCompareWindow();
    CompareWindow* compare = window_->compareWindow();
    if (!compare) {
        fail(QStringLiteral("no compare window"));
        return;
    }
    compare->resize(1280, 760);
    connect(compare, &CompareWindow::resultsReady, this, [this, compare]() {
        // The component with the largest support on each side.
        for (int side = 0; side < 2; ++side) {
            const ResultBundle& r = *compare->result(side);
            const auto it = std::max_element(r.supportShare.begin(), r.supportShare.end());
            compare->componentBox(side)->setValue(static_cast<int>(it - r.supportShare.begin()));
        }
        QTimer::singleShot(kSettleMs, this, [this, compare]() {
            if (!save(compare, QStringLiteral("compare"))) return;
            compare->close();
            shootEvaluation();
        });
    }, Qt::QueuedConnection);
}

void ScreenshotRunner::shootEvaluation() {
    window_->showEvaluationWindow();
    EvaluationWindow* evaluation = window_->evaluationWindow();
    if (!evaluation) {
        fail(QStringLiteral("no evaluation window"));
        return;
    }
    evaluation->resize(1200, 720);
    evaluation->componentList()->setText(QStringLiteral("2, 4, 8"));
    connect(evaluation->job(), &BackgroundJob::succeeded, this, [this, evaluation]() {
        QTimer::singleShot(kSettleMs, this, [this, evaluation]() {
            if (!save(evaluation, QStringLiteral("evaluate"))) return;
            evaluation->close();
            finish();
        });
    }, Qt::QueuedConnection);
    connect(evaluation->job(), &BackgroundJob::failed, this, [this](const QString& m) { fail(QStringLiteral("evaluation: ") + m); });
    evaluation->run();
}

bool ScreenshotRunner::save(QWidget* widget, const QString& name) {
    const QImage image = widget->grab().toImage();
    const int colours = distinctColours(image);
    const QString path = QDir(directory_).filePath(name + QStringLiteral(".png"));
    if (colours < 16) {
        fail(QStringLiteral("%1 looks blank (%2 colours)").arg(path).arg(colours));
        return false;
    }
    if (!image.save(path)) {
        fail(QStringLiteral("cannot write %1").arg(path));
        return false;
    }
    std::printf("wrote %s (%dx%d, %d colours)\n", qPrintable(path), image.width(), image.height(), colours);
    std::fflush(stdout);
    written_ << path;
    return true;
}

void ScreenshotRunner::fail(const QString& message) {
    if (failed_) return;
    failed_ = true;
    std::fprintf(stderr, "screenshots: %s\n", qPrintable(message));
    QCoreApplication::exit(1);
}

void ScreenshotRunner::finish() {
    if (failed_) return;
    window_->close();
    QCoreApplication::exit(0);
}

}  // namespace studio
