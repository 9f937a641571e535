#include "editing/drag_tool.h"

#include <QElapsedTimer>
#include <QCoreApplication>
#include <QMouseEvent>
#include <QThreadPool>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <omp.h>

#include "jobs/background_job.h"
#include "document/weight_range.h"
#include "document/document.h"
#include "editing/edit_history.h"
#include "view/scene_controller.h"
#include "sparsedg/fit/data_reach.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/local_drag.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/weight_fit.h"
#include "view/vtk_view_widget.h"

namespace studio {

namespace {

qint64 nowNs() {
    static QElapsedTimer clock;
    if (!clock.isValid()) clock.start();
    return clock.nsecsElapsed();
}

// Updates during a drag: one Levenberg-Marquardt iteration from the previous weights with a
// rank-one (Broyden) Jacobian update, the bench's drag update; the release: more of them, until
// an accepted step gains less than 1e-9 (a failed step gets a secant correction from its trial,
// the exact Jacobian when that fails too). (These continue from the last update: started again
// from the weights before the gesture they ended 9 px from the cursor where the path reached
// 0.5 px, on test_handles' pin case; so a weights-only release still depends on the moves solved.)
sdg::WeightFitOptions solveOptions(int components, bool final, bool prepare) {
    sdg::WeightFitOptions options = sdg::handleFitOptions();
    options.mu = DragTool::kPull;
    options.lower = Eigen::VectorXd::Constant(components, kMinWeight);
    options.upper = Eigen::VectorXd::Constant(components, kMaxWeight);
    options.maxIterations = prepare ? 0 : final ? 12 : 1;
    // An update relaxes the stillness once at most; the gesture carries it on to the next.
    if (!final) options.reachStages = 1;
    options.tolerance = 1e-9;
    options.rankOneUpdates = true;
    return options;
}

// A local edit's updates: one iteration from the last update's change, the rank-one Jacobian,
// one relaxation of the stillness at most (the gesture carries it on); the release: the full
// handleFitOptions(). The change is unbounded (LocalDrag ignores the bounds and the anchor) and
// pulled towards none by at least sdg::kLocalEditPull.
sdg::WeightFitOptions localOptions(bool final, double stillness) {
    sdg::WeightFitOptions options = sdg::handleFitOptions();
    if (final) return options;
    options.mu = DragTool::kPull;
    options.maxIterations = 1;
    options.reachStages = 1;
    options.tolerance = 1e-9;
    options.rankOneUpdates = true;
    options.stillness = stillness;
    return options;
}

QString describeReach(const DragReach& reach) {
    const QString radius = QString::number(reach.radius, 'f', 2);
    switch (reach.source) {
        case DragReach::Source::Override:
            return DragTool::tr("Drag reach %1 of the diagonal (the toolbar's falloff)").arg(radius);
        case DragReach::Source::Data:
            return DragTool::tr("Drag reach %1 of the diagonal (Auto: as far as the components that move vertex %2 move)")
                .arg(radius)
                .arg(reach.vertex);
        case DragReach::Source::DefaultUntilReady:
            return DragTool::tr("Drag reach %1 of the diagonal (Auto: the data reach is still being computed; the default until then)")
                .arg(radius);
        case DragReach::Source::DefaultNoComponent:
            return DragTool::tr("Drag reach %1 of the diagonal (Auto: no component moves vertex %2; the default)")
                .arg(radius)
                .arg(reach.vertex);
    }
    return {};
}

// A running mean over `count` values (count includes `value`).
void addToMean(double& mean, int count, double value) { mean += (value - mean) / count; }

}  // namespace

struct DragTool::Solver {
    std::shared_ptr<const ResultBundle> result;  // keeps the pose model and its editor alive
    std::unique_ptr<sdg::WeightFit> fit;         // built by the first solve, on the worker
    std::shared_ptr<const sdg::DataReach> reach;  // the result's, once made (GUI thread: set and read)
    // DataReach::radius keeps its geodesic solve's result: one worker at a time (a detached
    // preparation may still run beside the next press's).
    std::mutex reachMutex;
};

// A local gesture's drag, built by its first solve: its own, so that the preparation of a
// gesture that ended without a move (a click that pinned a vertex) can be left to finish on its
// own beside the next press's instead of making it wait.
struct DragTool::GestureDrag {
    std::unique_ptr<sdg::LocalDrag> drag;
    DragReach reach;  // the radius `drag` was made with, and why
};

struct DragTool::Outcome {
    Eigen::VectorXd weights;  // weights only: the solved weights
    sdg::EditedPose pose;     // a local edit: the pose before the gesture plus the edit
    sdg::Positions positions;  // ... and its positions (the preview for an update)
    double stillness = 0;
    double ms = 0;
    DragReach reach;      // a local edit: the radius of its drag
    double reachMs = 0;   // of `ms`: DataReach::radius at the press
    bool built = false;   // this request made the gesture's LocalDrag (the press's preparation)
    double buildMs = 0;   // ... in that time (reachMs included)
};

namespace {

// The drag's own pool: the solves run one at a time, but a click's preparation left detached
// (it cannot be stopped) must not hold up the next press's in the global pool's queue. Two
// threads more than that (the current solve and two detached preparations at once). The
// application owns it: detached workers may outlive the tool, and the pool waits for them.
QThreadPool* dragPool() {
    static QThreadPool* pool = []() {
        auto* p = new QThreadPool(QCoreApplication::instance());
        p->setMaxThreadCount(3);
        return p;
    }();
    return pool;
}

}  // namespace

DragTool::DragTool(Document* document, SceneController* scene, EditHistory* history, QObject* parent)
    : QObject(parent), document_(document), scene_(scene), history_(history), job_(new BackgroundJob(dragPool(), this)),
      reachJob_(new BackgroundJob(this)), falloff_(sdg::kDragFalloff) {
    scene_->view()->installEventFilter(this);
    connect(document_, &Document::resultChanged, this, &DragTool::onResultChanged);
    const auto stale = [this]() {
        if (applying_) return;
        ++generation_;  // undo, a slider, a new frame's weights, cleared edits: what is on the way is stale
        pending_.reset();
    };
    connect(document_, &Document::weightsChanged, this, stale);
    connect(document_, &Document::localEditsChanged, this, stale);
    connect(document_, &Document::handlesChanged, this, [this]() {
        if (!applying_) {
            ++generation_;
            pending_.reset();
            if (held_ >= static_cast<int>(document_->handles().size())) held_ = -1;
        }
        updateMarkers();
    });
    connect(scene_, &SceneController::shownChanged, this, &DragTool::updateMarkers);
    // The tool stays chosen in the other views (it acts in the edited pose only): Ctrl+1 and
    // back with Ctrl+4 find it as the user left it.
    connect(scene_, &SceneController::modeChanged, this, [this]() {
        updateCursor();
        updateMarkers();
    });
    connect(job_, &BackgroundJob::finished, this, &DragTool::onJobFinished);
    connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
        emit errorReported(tr("Drag failed"), tr("The weights for the handles could not be solved:\n%1").arg(message));
    });
    onResultChanged();
}

DragTool::~DragTool() = default;

void DragTool::setFalloff(double share) {
    share = !std::isfinite(share) || share < 0 ? kAutoFalloff : std::min(share, kMaxFalloff);
    if (share == falloff_) return;
    falloff_ = share;
    if (active_ && falloff_ == 0) prepareSolver();
    if (active_ && isAutoFalloff()) prepareReach();
    emit falloffChanged(falloff_);
}

void DragTool::setActive(bool on) {
    if (on == active_) return;
    active_ = on;
    if (on && falloff_ == 0) prepareSolver();  // a local drag builds its own at the press
    if (on && isAutoFalloff()) prepareReach();
    updateCursor();
    emit activeChanged(on);
}

void DragTool::updateCursor() {
    scene_->view()->setCursor(active_ && scene_->mode() == ViewMode::EditedPose ? Qt::CrossCursor : Qt::ArrowCursor);
}

// The solver's set-up (the components per triangle) on the pool once the tool is on, not at the
// first drag.
void DragTool::prepareSolver() {
    // inFlight_ first: while a solve runs its worker may be writing `fit`.
    if (inFlight_ || !solver_ || solver_->fit) return;
    inFlight_ = true;
    const std::shared_ptr<Solver> solver = solver_;
    job_->start(tr("Drag"), [solver](const sdg::ProgressCallback&) -> BackgroundJob::Continuation {
        if (!solver->fit) solver->fit = std::make_unique<sdg::WeightFit>(*solver->result->poses);
        return {};
    });
}

bool DragTool::hasDataReach() const { return solver_ && solver_->reach; }

// The result's DataReach (a pose per component and the geodesic factorisation) on the pool, on
// a job of its own so that drags go on meanwhile; the presses use it once it is there.
void DragTool::prepareReach() {
    if (!solver_ || solver_->reach || reachJob_->isRunning()) return;
    const std::shared_ptr<Solver> solver = solver_;
    reachJob_->start(tr("Data reach"), [this, solver](const sdg::ProgressCallback&) -> BackgroundJob::Continuation {
        auto reach = std::make_shared<const sdg::DataReach>(*solver->result->poses);
        return [this, solver, reach]() {
            if (solver != solver_) return;  // another result by now
            solver->reach = reach;
            emit dataReachReady();
        };
    });
}

bool DragTool::isBusy() const { return held_ >= 0 || inFlight_ || pending_.has_value() || awaitingFinal_; }

bool DragTool::usable() const {
    return active_ && document_->hasResult() && scene_->mode() == ViewMode::EditedPose && scene_->view()->hasMesh();
}

bool DragTool::eventFilter(QObject* watched, QEvent* event) {
    if (watched != scene_->view()) return false;
    switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonDblClick:  // a quick second press grabs too (not the camera reset)
            return usable() && onPress(static_cast<QMouseEvent*>(event));
        case QEvent::MouseMove: return onMove(static_cast<QMouseEvent*>(event));
        case QEvent::MouseButtonRelease: return onRelease(static_cast<QMouseEvent*>(event));
        default: return false;
    }
}

int DragTool::handleNear(const QPointF& position) const {
    const std::vector<PinnedHandle>& handles = document_->handles();
    int best = -1;
    double bestDistance = kGrabPixels;
    for (size_t i = 0; i < handles.size(); ++i) {
        const QPointF d = scene_->view()->project(handles[i].target) - position;
        const double distance = std::hypot(d.x(), d.y());
        if (distance <= bestDistance) best = static_cast<int>(i), bestDistance = distance;
    }
    return best;
}

void DragTool::setOwnHandles(const std::vector<PinnedHandle>& handles) {
    applying_ = true;
    document_->setHandles(handles);
    applying_ = false;
}

bool DragTool::onPress(QMouseEvent* event) {
    const QPointF position = event->position();
    if (event->button() == Qt::RightButton) {
        if (held_ >= 0) return true;
        const int h = handleNear(position);
        if (h < 0) return false;  // the camera's
        std::vector<PinnedHandle> handles = document_->handles();
        handles.erase(handles.begin() + h);
        history_->perform(tr("remove handle"), [&]() { setOwnHandles(handles); });
        swallowRightRelease_ = true;
        return true;
    }
    if (event->button() != Qt::LeftButton || held_ >= 0) return held_ >= 0;
    pressStartedNs_ = nowNs();
    // A gesture still waiting for its last solve ends here: its step comes first.
    if (gestureOpen_) finishGesture();
    if (event->modifiers() & Qt::ShiftModifier) return pinAt(position);

    int h = handleNear(position);
    std::vector<PinnedHandle> handles = document_->handles();
    pinnedNew_ = false;
    if (h < 0) {
        const int vertex = scene_->view()->pickVertex(position);
        if (vertex < 0) return false;  // not on the mesh: the camera's
        const auto it = std::find_if(handles.begin(), handles.end(), [vertex](const PinnedHandle& p) { return p.vertex == vertex; });
        if (it != handles.end()) {
            h = static_cast<int>(it - handles.begin());
        } else {
            const sdg::Positions& shown = scene_->shownPositions();
            if (vertex >= shown.rows()) return false;
            // A pin until it moves (a click without a drag leaves it one).
            handles.push_back(PinnedHandle{vertex, shown.row(vertex).transpose(), true});
            h = static_cast<int>(handles.size()) - 1;
            pinnedNew_ = true;
        }
    }
    history_->beginGesture();
    gestureOpen_ = true;
    gestureAnchor_ = document_->weights();
    gestureStillness_ = sdg::kHandleStillness;
    gestureLocal_ = falloff_ != 0;
    gestureBefore_ = document_->editedPose();
    gestureRadius_ = std::max(falloff_, 0.0);  // 0: Auto, resolved by the preparation
    gestureMoving_ = h;
    ++gestureId_;
    gestureDrag_ = gestureLocal_ ? std::make_shared<GestureDrag>() : nullptr;
    emit gestureStarted();
    held_ = h;
    moved_ = false;
    planePoint_ = handles[static_cast<size_t>(h)].target;
    grabOffset_ = scene_->view()->project(planePoint_) - position;
    if (pinnedNew_) {
        setOwnHandles(handles);
    } else {
        updateMarkers();
    }
    pressGuiNs_ = nowNs() - pressStartedNs_;
    // While the user aims: the gesture's local drag, once the press outlasts a click (a click
    // pins a vertex and needs no drag: its preparation would only hold up the next press), or
    // the first move, whichever comes first; a new handle set's adjoint solves at once.
    if (gestureLocal_) {
        const quint64 gesture = gestureId_;
        QTimer::singleShot(kClickMs, this, [this, gesture]() {
            if (held_ >= 0 && gestureOpen_ && gesture == gestureId_ && !moved_) requestSolve(Kind::Prepare);
        });
    } else if (pinnedNew_) {
        requestSolve(Kind::Prepare);
    }
    return true;
}

// Shift+click: a pin, a handle whose target is where the vertex is now (it holds still while
// other handles move); on a handle, nothing. One undo step, no solve (nothing moves).
bool DragTool::pinAt(const QPointF& position) {
    if (handleNear(position) >= 0) return true;
    const int vertex = scene_->view()->pickVertex(position);
    if (vertex < 0) return false;  // not on the mesh: the camera's
    const sdg::Positions& shown = scene_->shownPositions();
    std::vector<PinnedHandle> handles = document_->handles();
    if (vertex >= shown.rows()) return false;
    if (std::any_of(handles.begin(), handles.end(), [vertex](const PinnedHandle& p) { return p.vertex == vertex; })) return true;
    handles.push_back(PinnedHandle{vertex, shown.row(vertex).transpose(), true});
    history_->perform(tr("pin a vertex"), [&]() { setOwnHandles(handles); });
    // The new handle set's adjoint solves, before the next drag (a local drag builds its own).
    if (falloff_ == 0) requestSolve(Kind::Prepare);
    return true;
}

bool DragTool::onMove(QMouseEvent* event) {
    if (held_ < 0) return false;
    std::vector<PinnedHandle> handles = document_->handles();
    if (held_ >= static_cast<int>(handles.size())) return true;
    PinnedHandle& moving = handles[static_cast<size_t>(held_)];
    moving.target = scene_->view()->pointInViewPlane(event->position() + grabOffset_, planePoint_);
    moving.pin = false;  // a target the drag sets; it holds there from now on
    setOwnHandles(handles);
    moved_ = true;
    requestSolve(Kind::Update);
    return true;
}

bool DragTool::onRelease(QMouseEvent* event) {
    if (event->button() == Qt::RightButton && swallowRightRelease_) {
        swallowRightRelease_ = false;
        return true;
    }
    if (event->button() != Qt::LeftButton || held_ < 0) return false;
    held_ = -1;
    updateMarkers();
    if (moved_) {
        awaitingFinal_ = true;
        requestSolve(Kind::Final);
    } else {
        // A pin (or a click on a handle) without a move: no solve, and its local drag's
        // preparation, if it still waits, is dropped.
        if (pending_ && pending_->kind == Kind::Prepare && pending_->local && pending_->gesture == gestureId_) pending_.reset();
        finishGesture();
    }
    return true;
}

void DragTool::requestSolve(Kind kind) {
    if (!solver_ || document_->handles().empty()) return;
    Request request;
    request.handles = document_->handles();
    request.kind = kind;
    request.requestedNs = nowNs();
    request.anchor = gestureAnchor_;
    request.stillness = gestureStillness_;
    // A press-less preparation (Shift+click) is never local; everything within a gesture follows it.
    request.local = gestureOpen_ && gestureLocal_;
    if (request.local) {
        request.gesture = gestureId_;
        request.before = gestureBefore_;
        request.radius = gestureRadius_;
        request.reach = solver_->reach;
        request.drag = gestureDrag_;
        request.moving = gestureMoving_;
    }
    // The preparation of a gesture that ended without a move (a click) is of no use now: the
    // request does not wait for it (it finishes detached; it touches only its own drag).
    if (inFlight_ && running_.kind == Kind::Prepare && running_.local && (!gestureOpen_ || running_.gesture != gestureId_)) {
        ++statistics_.stalePreparations;
        inFlight_ = false;
    }
    if (inFlight_) {
        // Superseded: always solve the newest (a waiting preparation is no position).
        if (pending_ && pending_->kind != Kind::Prepare) ++statistics_.dropped;
        pending_ = std::move(request);
        return;
    }
    startSolve(request);
}

void DragTool::startSolve(const Request& request) {
    inFlight_ = true;
    running_ = RunningSolve{request.kind, request.local, request.gesture};
    const std::shared_ptr<Solver> solver = solver_;
    const Eigen::VectorXd start = document_->weights();
    const quint64 generation = generation_;
    job_->start(tr("Drag"), [this, solver, start, generation, request](const sdg::ProgressCallback&) -> BackgroundJob::Continuation {
        // One thread, as the bench measures it: a team of the pool's size would compete with the
        // GUI thread and a running decomposition. The setting is this thread's only, and restored.
        const int threads = omp_get_max_threads();
        omp_set_num_threads(1);
        struct Restore {
            int threads;
            ~Restore() { omp_set_num_threads(threads); }
        } restore{threads};
        QElapsedTimer timer;
        timer.start();
        Outcome outcome;
        if (request.local) {
            // The held handle is the edit's centre; the other handles hold where they are (pins:
            // they do not widen the falloff). Without a held handle every handle is a centre.
            std::vector<int> centres, holds;
            std::vector<size_t> order;
            for (size_t i = 0; i < request.handles.size(); ++i)
                if (request.moving < 0 || static_cast<int>(i) == request.moving) centres.push_back(request.handles[i].vertex), order.push_back(i);
            for (size_t i = 0; i < request.handles.size(); ++i)
                if (request.moving >= 0 && static_cast<int>(i) != request.moving) holds.push_back(request.handles[i].vertex), order.push_back(i);
            sdg::Positions targets(static_cast<Eigen::Index>(order.size()), 3);
            for (size_t r = 0; r < order.size(); ++r) targets.row(static_cast<Eigen::Index>(r)) = request.handles[order[r]].target.transpose();
            // The gesture's drag: the pose before it, the centres and the holds are fixed at its press.
            GestureDrag& gesture = *request.drag;
            if (!gesture.drag || gesture.drag->centres() != centres || gesture.drag->holds() != holds) {
                gesture.drag.reset();
                // Auto: the data's reach at the dragged vertex (the default until it is ready,
                // or where no component moves the vertex).
                DragReach reach{DragReach::Source::Override, request.radius, centres.empty() ? -1 : centres.front()};
                if (!(request.radius > 0)) {
                    reach.radius = sdg::kDragFalloff;
                    reach.source = DragReach::Source::DefaultUntilReady;
                    if (request.reach && reach.vertex >= 0) {
                        QElapsedTimer reachTimer;
                        reachTimer.start();
                        double fromData = 0;
                        {
                            const std::lock_guard<std::mutex> lock(solver->reachMutex);
                            fromData = request.reach->radius(reach.vertex);
                        }
                        outcome.reachMs = static_cast<double>(reachTimer.nsecsElapsed()) * 1e-6;
                        if (std::isfinite(fromData) && fromData > 0) {
                            reach.radius = std::min(fromData, kMaxFalloff);
                            reach.source = DragReach::Source::Data;
                        } else {
                            reach.source = DragReach::Source::DefaultNoComponent;
                        }
                    }
                }
                gesture.drag =
                    std::make_unique<sdg::LocalDrag>(*solver->result->editor, request.before, centres, reach.radius, holds);
                gesture.reach = reach;
                outcome.built = true;
                outcome.buildMs = static_cast<double>(timer.nsecsElapsed()) * 1e-6;  // the reach included
            }
            outcome.reach = gesture.reach;
            if (request.kind != Kind::Prepare) {
                const bool final = request.kind == Kind::Final;
                // The release settles from the press, not from the last update solved: the same
                // release gives the same pose however many moves a busy machine dropped.
                sdg::LocalEditFit fit = final ? gesture.drag->settle(targets, localOptions(true, request.stillness))
                                              : gesture.drag->update(targets, localOptions(false, request.stillness), true);
                outcome.pose = request.before;
                outcome.pose.edits.push_back(std::move(fit.edit));
                outcome.positions = std::move(fit.pose);
                outcome.stillness = fit.fit.stillness;
            }
        } else {
            if (!solver->fit) solver->fit = std::make_unique<sdg::WeightFit>(*solver->result->poses);
            sdg::VertexTargets targets;
            targets.positions.resize(static_cast<Eigen::Index>(request.handles.size()), 3);
            for (size_t i = 0; i < request.handles.size(); ++i) {
                targets.vertices.push_back(request.handles[i].vertex);
                targets.positions.row(static_cast<Eigen::Index>(i)) = request.handles[i].target.transpose();
            }
            // Reference placement: where PoseModel::pose, the edited pose, puts the vertices.
            solver->fit->setTargets(targets, sdg::FitPlacement::Reference);
            sdg::WeightFitOptions options =
                solveOptions(static_cast<int>(start.size()), request.kind == Kind::Final, request.kind == Kind::Prepare);
            if (request.anchor.size() == start.size()) options.anchor = request.anchor;
            options.stillness = request.stillness;
            const sdg::WeightFitResult result = solver->fit->solve(start, options);
            outcome.weights = result.weights;
            outcome.stillness = result.stillness;
        }
        outcome.ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
        return [this, generation, outcome = std::move(outcome), request]() {
            if (generation == generation_ && request.kind != Kind::Prepare && (!request.local || request.gesture == gestureId_))
                gestureStillness_ = std::min(gestureStillness_, outcome.stillness);
            onSolved(generation, outcome, request);
        };
    });
}

void DragTool::onSolved(quint64 generation, const Outcome& outcome, const Request& request) {
    // The press's preparation (whichever request of the gesture made its LocalDrag: a Prepare,
    // or the first move when the Prepare was superseded while an earlier solve ran).
    if (outcome.built && request.local && request.gesture == gestureId_) {
        DragStatistics& s = statistics_;
        const int n = ++s.presses;
        const double guiMs = static_cast<double>(pressGuiNs_) * 1e-6;
        const double latencyMs = static_cast<double>(nowNs() - pressStartedNs_) * 1e-6;
        addToMean(s.pressGuiMeanMs, n, guiMs);
        addToMean(s.pressReachMeanMs, n, outcome.reachMs);
        addToMean(s.pressPrepareMeanMs, n, outcome.buildMs);
        addToMean(s.pressLatencyMeanMs, n, latencyMs);
        s.pressGuiMaxMs = std::max(s.pressGuiMaxMs, guiMs);
        s.pressPrepareMaxMs = std::max(s.pressPrepareMaxMs, outcome.buildMs);
        s.pressLatencyMaxMs = std::max(s.pressLatencyMaxMs, latencyMs);
        lastReach_ = outcome.reach;
        emit reachUsed(describeReach(lastReach_));
    }
    if (request.kind == Kind::Prepare) return;  // the pose stays as it is
    const double solveMs = outcome.ms;
    const Eigen::Index K = document_->weights().size();
    const bool current = generation == generation_ && document_->hasResult() &&
                         (request.local ? request.gesture == gestureId_ && outcome.pose.weights.size() == K
                                        : outcome.weights.size() == K);
    if (!current) {
        ++statistics_.dropped;
        return;
    }
    applying_ = true;
    if (request.local) {
        // The worker's positions are the view's: it need not pose them again.
        scene_->offerPositions(outcome.pose, outcome.positions, request.kind == Kind::Final);
        document_->setEditedPose(outcome.pose);
    } else {
        document_->setWeights(outcome.weights);
    }
    applying_ = false;
    const double latencyMs = static_cast<double>(nowNs() - request.requestedNs) * 1e-6;
    DragStatistics& s = statistics_;
    if (request.kind == Kind::Final) {
        s.finalMeanMs = (s.finalMeanMs * s.finalSolves + solveMs) / (s.finalSolves + 1);
        ++s.finalSolves;
        emit weightsSolved();
        return;
    }
    s.solveMeanMs = (s.solveMeanMs * s.solves + solveMs) / (s.solves + 1);
    s.latencyMeanMs = (s.latencyMeanMs * s.solves + latencyMs) / (s.solves + 1);
    s.solveMaxMs = std::max(s.solveMaxMs, solveMs);
    s.latencyMaxMs = std::max(s.latencyMaxMs, latencyMs);
    ++s.solves;
    emit weightsSolved();
}

// BackgroundJob's finished comes after the continuation, once the job may start again.
void DragTool::onJobFinished() {
    inFlight_ = false;
    if (pending_) {
        const Request next = std::move(*pending_);
        pending_.reset();
        startSolve(next);
        return;
    }
    if (awaitingFinal_ && held_ < 0) finishGesture();
}

void DragTool::finishGesture() {
    awaitingFinal_ = false;
    if (!gestureOpen_) return;
    gestureOpen_ = false;
    history_->endGesture(pinnedNew_ ? (moved_ ? tr("pin and drag a handle") : tr("pin a vertex")) : tr("drag a handle"));
    emit gestureFinished();
}

void DragTool::onResultChanged() {
    job_->cancel();  // detaches: a solve of the previous result is dropped
    reachJob_->cancel();
    inFlight_ = false;
    pending_.reset();
    ++generation_;
    held_ = -1;
    gestureOpen_ = false;  // the history was cleared with the result
    awaitingFinal_ = false;
    solver_.reset();
    if (document_->hasResult()) {
        solver_ = std::make_shared<Solver>();
        solver_->result = document_->result();
        if (active_) prepareSolver();
        if (active_ && isAutoFalloff()) prepareReach();
    }
    updateMarkers();
}

void DragTool::updateMarkers() {
    VtkViewWidget* view = scene_->view();
    const std::vector<PinnedHandle>& handles = document_->handles();
    if (handles.empty() || scene_->mode() != ViewMode::EditedPose || !view->hasMesh()) {
        if (view->handleMarkerCount() > 0) view->setHandleMarkers(sdg::Positions(0, 3), sdg::Positions(0, 3), -1);
        return;
    }
    const sdg::Positions& shown = scene_->shownPositions();
    sdg::Positions targets(static_cast<Eigen::Index>(handles.size()), 3), attached(static_cast<Eigen::Index>(handles.size()), 3);
    std::vector<bool> pins(handles.size());
    for (size_t i = 0; i < handles.size(); ++i) {
        const Eigen::Index row = static_cast<Eigen::Index>(i);
        pins[i] = handles[i].pin;
        targets.row(row) = handles[i].target.transpose();
        if (handles[i].vertex < shown.rows()) {
            attached.row(row) = shown.row(handles[i].vertex);
        } else {
            attached.row(row) = targets.row(row);
        }
    }
    view->setHandleMarkers(targets, attached, held_, pins);
}

}  // namespace studio
