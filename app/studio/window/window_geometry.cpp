#include "window/window_geometry.h"

#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <algorithm>

#include "docks/component_dock.h"
#include "docks/pose_library_dock.h"
#include "docks/timeline_dock.h"

namespace studio {

namespace {

constexpr int kLargestFirstWidth = 1600;
constexpr int kLargestFirstHeight = 1000;
constexpr int kTabbedBelowHeight = 900;

QRect availableGeometry(const QMainWindow& window) {
    const QScreen* screen = window.screen() ? window.screen() : QGuiApplication::primaryScreen();
    return screen ? screen->availableGeometry() : QRect(0, 0, kLargestFirstWidth, kLargestFirstHeight);
}

}  // namespace

void sizeFirstStartDocks(QMainWindow& window, const WindowDocks& docks) {
    // The timeline a fifth of the height. Below 900 px the right column cannot hold both the
    // Components table and the pose library: they become tabs, the Components one in front.
    const int height = window.height();
    window.resizeDocks({docks.timeline}, {std::max(docks.timeline->minimumHeight(), height / 5)}, Qt::Vertical);
    if (height < kTabbedBelowHeight) {
        window.tabifyDockWidget(docks.components, docks.poses);
        docks.components->raise();
        return;
    }
    const int column = docks.components->height() + docks.poses->height();
    window.resizeDocks({docks.components, docks.poses}, {column * 2 / 3, column - column * 2 / 3}, Qt::Vertical);
}

void keepFrameOnScreen(QMainWindow& window) {
    if (window.isMaximized() || window.isFullScreen()) return;
    const QRect available = availableGeometry(window);
    const QRect frame = window.frameGeometry();
    if (available.contains(frame)) return;
    const QSize margins = frame.size() - window.size();  // the window manager's frame
    window.resize(window.size().boundedTo(available.size() - margins));
    const QRect moved = window.frameGeometry();
    window.move(std::clamp(moved.left(), available.left(), available.left() + available.width() - moved.width()),
                std::clamp(moved.top(), available.top(), available.top() + available.height() - moved.height()));
}

bool restoreWindowLayout(QMainWindow& window, const QByteArray& geometry, const QByteArray& state) {
    const QRect available = availableGeometry(window);
    if (geometry.isEmpty() || !window.restoreGeometry(geometry)) {
        const QSize size = available.size().boundedTo(QSize(kLargestFirstWidth, kLargestFirstHeight));
        window.resize(size);
        window.move(available.center() - QPoint(size.width() / 2, size.height() / 2));
        return true;
    }
    window.restoreState(state);
    if (window.isMaximized() || window.isFullScreen()) return false;
    // Saved on a larger screen or elsewhere: no larger than this one, and on it.
    QRect g = window.geometry();
    g.setSize(g.size().boundedTo(available.size()));
    g.moveLeft(std::clamp(g.left(), available.left(), available.left() + available.width() - g.width()));
    g.moveTop(std::clamp(g.top(), available.top(), available.top() + available.height() - g.height()));
    window.setGeometry(g);
    return false;
}

}  // namespace studio
