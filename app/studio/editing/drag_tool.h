#pragma once
// The Drag tool of the Edited pose view (direct manipulation). With the tool on, a left press on
// the mesh pins the vertex under the cursor (a handle) and drags it in the view plane (Shift+click
// pins it where it is, without a drag: a handle that holds still); a press on
// a handle drags that handle; a right press on a handle removes it; presses elsewhere still move
// the camera. While a handle moves, the edited pose is solved so that every pinned vertex reaches
// its target, on the thread pool: one solve at a time, and only the newest handle position waits
// (stale ones are dropped). The release solves once more to convergence; the whole press-drag-
// release is one undo step. The handles live in the Document.
//
// With a falloff (sdg::kDragFalloff by default, a share of the bounding-box diagonal, as the CLI's
// drags; or Auto: the reach sdg::DataReach gives at the pressed vertex, what the components that
// move it move, which measured less local: docs/quality.md "Local control") a
// gesture is a local edit (sdg::LocalDrag, fit/local_drag.h): built at the press on the pool
// from the edited pose then and every handle (pins included, as centres whose targets are their
// handles'), updated with each move (the plain solve), settled at the release, and appended to
// the edited pose's local edits: nothing beyond the falloff moves, and the handles land on their
// targets. With falloff 0 ("weights only") the gesture changes the K weights alone
// (sdg::WeightFit with sdg::handleFitOptions: bounded by the slider range, the mesh away from the
// handles kept in shape, relaxed only as far as the handles need). The DataReach is made once per
// result on the pool; until it is ready (or where no component moves the vertex) an Auto press
// uses sdg::kDragFalloff. Every handle keeps its target until it is removed: a drag moves one,
// the others hold theirs (pins and earlier drags' targets alike).
#include <Eigen/Core>
#include <QObject>
#include <QPointF>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "editing/pinned_handle.h"
#include "sparsedg/core/edited_pose.h"

namespace sdg {
class DataReach;
}

class QMouseEvent;

namespace studio {

class BackgroundJob;
class Document;
class EditHistory;
class SceneController;

// What the solves of the drags so far cost (reset with resetStatistics).
struct DragStatistics {
    int solves = 0;           // drag updates applied (the releases' final solves apart)
    int dropped = 0;          // handle positions superseded before they were solved
    double solveMeanMs = 0;   // worker time of an update: WeightFit::setTargets + solve, or LocalDrag::update
    double solveMaxMs = 0;
    double latencyMeanMs = 0;  // from the mouse move to its pose in the Document
    double latencyMaxMs = 0;
    int finalSolves = 0;       // at the releases: to convergence
    double finalMeanMs = 0;
    // The presses of local drags: the GUI thread's share (the press handler) and the worker's
    // preparation (the reach at the vertex, then sdg::LocalDrag's construction), and from the
    // press to the prepared drag on the GUI thread.
    int presses = 0;
    double pressGuiMeanMs = 0, pressGuiMaxMs = 0;
    double pressReachMeanMs = 0;       // of the worker's: DataReach::radius (Auto only)
    double pressPrepareMeanMs = 0, pressPrepareMaxMs = 0;  // the worker's, reach included
    double pressLatencyMeanMs = 0, pressLatencyMaxMs = 0;
    int stalePreparations = 0;  // clicks' preparations the next request did not wait for
};

// Which reach a local drag used, for the status bar.
struct DragReach {
    enum class Source { Override, Data, DefaultUntilReady, DefaultNoComponent };
    Source source = Source::Override;
    double radius = 0;  // share of the diagonal
    int vertex = -1;
};

class DragTool : public QObject {
    Q_OBJECT
public:
    DragTool(Document* document, SceneController* scene, EditHistory* history, QObject* parent = nullptr);
    ~DragTool() override;

    // On: the tool the user chose. It acts in the Edited pose view only and stays on while another
    // view is shown (usable() says whether it acts now).
    void setActive(bool on);
    bool isActive() const { return active_; }
    // How far a drag reaches: kAutoFalloff (any negative value: from the data, DataReach), a
    // share of the rest pose's bounding-box diagonal (> 0: a local edit of that radius) or 0 (the
    // weights only). Takes effect at the next press.
    void setFalloff(double share);
    double falloff() const { return falloff_; }
    bool isAutoFalloff() const { return falloff_ < 0; }
    static constexpr double kAutoFalloff = -1.0;
    static constexpr double kMaxFalloff = 2.0;
    // The result's DataReach is ready (Auto presses use it from then on).
    bool hasDataReach() const;
    // The reach of the last local drag's press (set once its preparation ran).
    const DragReach& lastReach() const { return lastReach_; }
    // A handle is held, or a solve runs or waits.
    bool isBusy() const;
    // A solve runs or waits.
    bool isSolving() const { return inFlight_ || pending_.has_value(); }
    int heldHandle() const { return held_; }  // index into Document::handles(), -1: none
    const DragStatistics& statistics() const { return statistics_; }
    void resetStatistics() { statistics_ = {}; }
    BackgroundJob* job() const { return job_; }

    // A press this close to a handle's marker (widget pixels) grabs it.
    static constexpr double kGrabPixels = 10;
    // A press shorter than this is a click (it pins): a local drag is prepared only after it
    // (or at the first move).
    static constexpr int kClickMs = 120;
    // The pull towards the weights before each update (WeightFitOptions::mu; normalised units).
    static constexpr double kPull = 1e-8;

signals:
    void activeChanged(bool on);
    void weightsSolved();    // a solve's weights (or local edit) were applied to the Document
    void falloffChanged(double share);
    void gestureStarted();   // a press grabbed a handle (or pinned a vertex)
    void gestureFinished();  // after a release: the last solve landed and the undo step exists
    void errorReported(const QString& title, const QString& message);
    void reachUsed(const QString& description);  // which reach a local drag's press used
    void dataReachReady();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Solver;  // the current result's WeightFit and the gesture's LocalDrag; one worker uses them at a time
    struct Outcome;  // what a solve gives
    struct GestureDrag;  // a local gesture's LocalDrag
    // Prepare: at a press, the solver's per-handle work ahead of the first move (WeightFit::setTargets
    // and the Jacobian at the current weights; or the gesture's LocalDrag); the pose stays.
    // Update: a move. Final: the release.
    enum class Kind { Prepare, Update, Final };
    struct Request {
        std::vector<PinnedHandle> handles;
        Kind kind = Kind::Update;
        qint64 requestedNs = 0;
        Eigen::VectorXd anchor;  // the weights before the gesture: what the stillness keeps
        double stillness = 0;    // the gesture's stillness so far (relaxed as the handles need)
        // A local edit: the gesture it belongs to, the edited pose at its press and the falloff.
        bool local = false;
        quint64 gesture = 0;
        sdg::EditedPose before;
        double radius = 0;  // <= 0: Auto (from `reach`, else sdg::kDragFalloff)
        std::shared_ptr<const sdg::DataReach> reach;
        std::shared_ptr<GestureDrag> drag;  // the gesture's (a local edit)
        int moving = -1;  // the held handle (index into `handles`): the edit's centre; -1: all are
    };

    bool usable() const;
    void updateCursor();  // the cross while the tool acts on the view
    void prepareSolver();
    void prepareReach();  // the result's DataReach, on the pool, once
    bool onPress(QMouseEvent* event);
    bool onMove(QMouseEvent* event);
    bool onRelease(QMouseEvent* event);
    int handleNear(const QPointF& position) const;
    void setOwnHandles(const std::vector<PinnedHandle>& handles);
    bool pinAt(const QPointF& position);
    void requestSolve(Kind kind);
    void startSolve(const Request& request);
    void onSolved(quint64 generation, const Outcome& outcome, const Request& request);
    void onJobFinished();
    void finishGesture();
    void onResultChanged();
    void updateMarkers();

    Document* document_;
    SceneController* scene_;
    EditHistory* history_;
    BackgroundJob* job_;
    BackgroundJob* reachJob_;
    std::shared_ptr<Solver> solver_;
    DragReach lastReach_;
    bool active_ = false;
    double falloff_;

    // The gesture.
    int held_ = -1;
    bool gestureOpen_ = false;
    bool pinnedNew_ = false;
    Eigen::VectorXd gestureAnchor_;  // the weights when the gesture began
    double gestureStillness_ = 0;
    bool gestureLocal_ = false;      // a local edit (the falloff was > 0 at the press)
    sdg::EditedPose gestureBefore_;  // the edited pose when the gesture began
    double gestureRadius_ = 0;
    int gestureMoving_ = -1;  // the handle the gesture drags (its local edit's centre; the others hold)
    quint64 gestureId_ = 0;          // counts presses: a local solve of an earlier gesture is dropped
    qint64 pressStartedNs_ = 0;      // when the press handler began
    qint64 pressGuiNs_ = 0;          // how long it took
    bool moved_ = false;
    bool awaitingFinal_ = false;
    bool swallowRightRelease_ = false;
    QPointF grabOffset_;           // handle marker minus press point, kept while dragging
    Eigen::Vector3d planePoint_;   // the drag plane: through the handle at the press, facing the camera

    // The solves.
    bool inFlight_ = false;
    struct RunningSolve {
        Kind kind = Kind::Update;
        bool local = false;
        quint64 gesture = 0;
    } running_;  // what inFlight_ runs
    std::shared_ptr<GestureDrag> gestureDrag_;
    std::optional<Request> pending_;
    quint64 generation_ = 0;  // bumped by edits from elsewhere: older solves are dropped
    bool applying_ = false;   // the Document changes come from this tool
    DragStatistics statistics_;
};

}  // namespace studio
