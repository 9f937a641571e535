#include "editing/drag_tool.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <algorithm>
#include <cmath>
#include <omp.h>

#include "jobs/background_job.h"
#include "docks/component_model.h"
#include "document/document.h"
#include "editing/edit_history.h"
#include "view/scene_controller.h"
#include "sparsedg/model/weight_fit.h"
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
// the exact Jacobian when that fails too).
sdg::WeightFitOptions solveOptions(int components, bool final, bool prepare) {
    sdg::WeightFitOptions options = sdg::handleFitOptions();
    options.mu = DragTool::kPull;
    options.lower = Eigen::VectorXd::Constant(components, ComponentModel::kMinWeight);
    options.upper = Eigen::VectorXd::Constant(components, ComponentModel::kMaxWeight);
    options.maxIterations = prepare ? 0 : final ? 12 : 1;
    // An update relaxes the stillness once at most; the gesture carries it on to the next.
    if (!final) options.reachStages = 1;
    options.tolerance = 1e-9;
    options.rankOneUpdates = true;
    return options;
}

}  // namespace

struct DragTool::Solver {
    std::shared_ptr<const ResultBundle> result;  // keeps the pose model alive
    std::unique_ptr<sdg::WeightFit> fit;         // built by the first solve, on the worker
};

DragTool::DragTool(Document* document, SceneController* scene, EditHistory* history, QObject* parent)
    : QObject(parent), document_(document), scene_(scene), history_(history), job_(new BackgroundJob(this)) {
    scene_->view()->installEventFilter(this);
    connect(document_, &Document::resultChanged, this, &DragTool::onResultChanged);
    connect(document_, &Document::weightsChanged, this, [this]() {
        if (applying_) return;
        ++generation_;  // undo, a slider, a new frame's weights: what is on the way is stale
        pending_.reset();
    });
    connect(document_, &Document::handlesChanged, this, [this]() {
        if (!applying_) {
            ++generation_;
            pending_.reset();
            if (held_ >= static_cast<int>(document_->handles().size())) held_ = -1;
        }
        updateMarkers();
    });
    connect(scene_, &SceneController::shownChanged, this, &DragTool::updateMarkers);
    connect(scene_, &SceneController::modeChanged, this, [this](ViewMode mode) {
        if (mode != ViewMode::EditedPose) setActive(false);
        updateMarkers();
    });
    connect(job_, &BackgroundJob::finished, this, &DragTool::onJobFinished);
    connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
        emit errorReported(tr("Drag failed"), tr("The weights for the handles could not be solved:\n%1").arg(message));
    });
    onResultChanged();
}

DragTool::~DragTool() = default;

void DragTool::setActive(bool on) {
    if (on == active_) return;
    active_ = on;
    if (on) prepareSolver();
    scene_->view()->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
    emit activeChanged(on);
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
            handles.push_back(PinnedHandle{vertex, shown.row(vertex).transpose()});
            h = static_cast<int>(handles.size()) - 1;
            pinnedNew_ = true;
        }
    }
    history_->beginGesture();
    gestureOpen_ = true;
    gestureAnchor_ = document_->weights();
    gestureStillness_ = sdg::kHandleStillness;
    emit gestureStarted();
    held_ = h;
    moved_ = false;
    planePoint_ = handles[static_cast<size_t>(h)].target;
    grabOffset_ = scene_->view()->project(planePoint_) - position;
    if (pinnedNew_) {
        setOwnHandles(handles);
        requestSolve(Kind::Prepare);  // a new handle set: its adjoint solves while the user aims
    } else {
        updateMarkers();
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
    handles.push_back(PinnedHandle{vertex, shown.row(vertex).transpose()});
    history_->perform(tr("pin a vertex"), [&]() { setOwnHandles(handles); });
    requestSolve(Kind::Prepare);  // the new handle set's adjoint solves, before the next drag
    return true;
}

bool DragTool::onMove(QMouseEvent* event) {
    if (held_ < 0) return false;
    std::vector<PinnedHandle> handles = document_->handles();
    if (held_ >= static_cast<int>(handles.size())) return true;
    handles[static_cast<size_t>(held_)].target = scene_->view()->pointInViewPlane(event->position() + grabOffset_, planePoint_);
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
        finishGesture();  // a pin (or a click on a handle) without a move: no solve
    }
    return true;
}

void DragTool::requestSolve(Kind kind) {
    if (!solver_ || document_->handles().empty()) return;
    Request request{document_->handles(), kind, nowNs(), gestureAnchor_, gestureStillness_};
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
        const double ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
        return [this, generation, weights = result.weights, ms, request, stillness = result.stillness]() {
            if (generation == generation_) gestureStillness_ = std::min(gestureStillness_, stillness);
            onSolved(generation, weights, ms, request);
        };
    });
}

void DragTool::onSolved(quint64 generation, const Eigen::VectorXd& weights, double solveMs, const Request& request) {
    if (request.kind == Kind::Prepare) return;  // the weights stay as they are
    if (generation != generation_ || !document_->hasResult() || weights.size() != document_->weights().size()) {
        ++statistics_.dropped;
        return;
    }
    applying_ = true;
    document_->setWeights(weights);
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
    for (size_t i = 0; i < handles.size(); ++i) {
        const Eigen::Index row = static_cast<Eigen::Index>(i);
        targets.row(row) = handles[i].target.transpose();
        if (handles[i].vertex < shown.rows()) {
            attached.row(row) = shown.row(handles[i].vertex);
        } else {
            attached.row(row) = targets.row(row);
        }
    }
    view->setHandleMarkers(targets, attached, held_);
}

}  // namespace studio
