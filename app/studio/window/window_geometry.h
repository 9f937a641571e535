#pragma once
// The main window's size and place on the screen it opens on. A first start takes the screen's
// available geometry up to 1600 x 1000, with the docks sized so that the timeline and the
// Components table (six rows and more) fit (below 900 px the pose library is a tab beside it); a saved geometry from another screen comes back
// clamped to this one; once shown, the window manager's frame is kept on the screen too.
#include <QByteArray>

class QMainWindow;

namespace studio {

class ComponentDock;
class PoseLibraryDock;
class TimelineDock;

struct WindowDocks {
    ComponentDock* components;
    PoseLibraryDock* poses;
    TimelineDock* timeline;
};

// `geometry` and `state`: QMainWindow::saveGeometry and saveState of an earlier run (empty: none);
// true on a first start (nothing to restore).
bool restoreWindowLayout(QMainWindow& window, const QByteArray& geometry, const QByteArray& state);
// After the first show (the layout and the frame are known then): shrinks and moves the window so
// that its frame is inside the screen; sizes the docks of a first start.
void keepFrameOnScreen(QMainWindow& window);
void sizeFirstStartDocks(QMainWindow& window, const WindowDocks& docks);

}  // namespace studio
