#include "editing/marker_fit.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <cmath>
#include <memory>

#include "document/document.h"
#include "document/result_bundle.h"
#include "editing/edit_history.h"
#include "jobs/background_job.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/fit/handle_defaults.h"
#include "sparsedg/fit/handle_fit.h"
#include "sparsedg/fit/local_editor.h"
#include "sparsedg/fit/mesh_ik.h"
#include "sparsedg/fit/weight_fit.h"
#include "sparsedg/io/handles_file.h"

namespace studio {

namespace {

double restDiagonalOf(const sdg::Positions& x) {
    if (x.rows() == 0) return 0;
    return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm();
}

bool reportStage(const sdg::ProgressCallback& progress, const char* stage, int step, int total) {
    sdg::ProgressInfo info;
    info.stage = stage;
    info.step = step;
    info.total = total;
    return !progress || progress(info);
}

}  // namespace

MarkerFit::MarkerFit(Document* document, EditHistory* history, QWidget* dialogParent)
    : QObject(dialogParent), document_(document), history_(history), parent_(dialogParent),
      action_(new QAction(tr("Fit to &Markers..."), this)), job_(new BackgroundJob(this)), chooser_(&MarkerFit::askWithDialog) {
    action_->setObjectName(QStringLiteral("fitToMarkersAction"));
    action_->setToolTip(tr("Pose from a handles file (lines 'vertex x y z', as sparsedg fit --handles): mesh IK's weights "
                           "and a thin plate, or the weights and a rigid motion for markers in their own placement; the "
                           "file's vertices become handles"));
    connect(action_, &QAction::triggered, this, &MarkerFit::chooseAndFit);
    connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
        emit errorReported(tr("Fit to markers failed"), tr("%1\n\nThe pose is unchanged.").arg(message));
    });
    connect(document_, &Document::resultChanged, this, [this]() {
        job_->cancel();  // a fit of the previous result is dropped
        updateEnabled();
    });
    updateEnabled();
}

void MarkerFit::updateEnabled() { action_->setEnabled(document_->hasResult()); }

void MarkerFit::chooseAndFit() {
    if (!document_->hasResult()) return;
    QString start = lastFolder_;
    if (start.isEmpty()) start = document_->hasSequence() ? document_->sequenceFolder() : QFileInfo(document_->resultPath()).absolutePath();
    const std::optional<MarkerFitChoice> choice = chooser_(parent_, start);
    if (!choice || choice->path.isEmpty()) return;
    lastFolder_ = QFileInfo(choice->path).absolutePath();
    fit(*choice);
}

void MarkerFit::fit(const MarkerFitChoice& choice) {
    if (!document_->hasResult()) return;
    const std::shared_ptr<const ResultBundle> result = document_->result();
    // The carry's local edit covers the surface, as the default fit's thin plate does
    // (fit/handle_plate.h; docs/studio.md has how near the two poses are).
    const double radius = sdg::kWholeSurfaceFalloff;
    const QString path = choice.path;
    const bool rigid = choice.rigid;
    job_->start(tr("Fit to markers"), [this, result, path, rigid, radius](const sdg::ProgressCallback& progress) -> BackgroundJob::Continuation {
        const sdg::PoseModel& model = *result->poses;
        const sdg::Decomposition& d = *result->decomposition;
        const int V = static_cast<int>(d.reference.rows());
        if (!reportStage(progress, "reading the handles file", 1, 3)) throw sdg::Cancelled();
        const sdg::VertexTargets targets = sdg::readHandlesFile(path.toStdString(), V);
        if (!reportStage(progress, rigid ? "weights and rigid motion" : "mesh IK", 2, 3)) throw sdg::Cancelled();
        MarkerFitOutcome outcome;
        const sdg::Positions rest = model.pose(Eigen::VectorXd::Zero(d.componentCount()));
        const double diagonal = restDiagonalOf(rest);
        std::vector<PinnedHandle> handles;
        sdg::Positions referenceTargets = targets.positions;
        if (rigid) {
            sdg::WeightFit weightFit(model);
            const sdg::HandleFit h = sdg::fitHandlesRigidly(model, weightFit, targets, Eigen::VectorXd::Zero(d.componentCount()),
                                                            sdg::handleFitOptions());
            outcome.pose.weights = h.fit.weights;
            outcome.worstHandleShare = h.worstShare;
            referenceTargets = h.motion.applyInverse(targets.positions);  // where the drags live
            outcome.method = tr("weights only, rigid (%1 rounds)").arg(h.rounds);
        } else {
            // Each linearisation asks whether the user cancelled (the fit stops at once).
            const sdg::HandleFit h = sdg::fitHandlesMeshIk(model, targets, {}, nullptr, progress);
            if (!reportStage(progress, "the carry as a local edit", 3, 3)) throw sdg::Cancelled();
            sdg::EditedPose weights;
            weights.weights = h.fit.weights;
            // The weights held (no iteration): the local edit's offsets alone take the handles
            // the rest of the way, as mesh IK's carry does.
            sdg::WeightFitOptions options = sdg::handleFitOptions();
            options.maxIterations = 0;
            const sdg::LocalEditFit carry = result->editor->fit(targets, weights, radius, options);
            outcome.pose = weights;
            outcome.pose.edits.push_back(carry.edit);
            double worst = 0;
            for (size_t i = 0; i < targets.vertices.size(); ++i)
                worst = std::max(worst, (carry.pose.row(targets.vertices[i]) - targets.positions.row(static_cast<Eigen::Index>(i))).norm());
            outcome.worstHandleShare = diagonal > 0 ? worst / diagonal : 0;
            outcome.method = tr("mesh IK and a thin plate");
        }
        for (size_t i = 0; i < targets.vertices.size(); ++i)
            handles.push_back(PinnedHandle{targets.vertices[i], referenceTargets.row(static_cast<Eigen::Index>(i)).transpose(), false});
        outcome.handles = std::move(handles);
        // On the GUI thread, only if the job was neither cancelled nor failed.
        return [this, outcome = std::move(outcome)]() { apply(outcome); };
    });
}

void MarkerFit::apply(const MarkerFitOutcome& outcome) {
    // A drag under way finishes its own undo step first.
    if (history_->inGesture()) {
        auto connection = std::make_shared<QMetaObject::Connection>();
        *connection = connect(history_, &EditHistory::gestureChanged, this, [this, outcome, connection](bool open) {
            if (open) return;
            disconnect(*connection);
            apply(outcome);
        });
        return;
    }
    last_ = outcome;
    history_->perform(tr("fit to markers"), [this, &outcome]() {
        document_->setEditedPose(outcome.pose);
        document_->setHandles(outcome.handles);
    });
    emit fitted(tr("Fitted %1 markers (%2): worst handle %3% of the diagonal")
                    .arg(outcome.handles.size())
                    .arg(outcome.method)
                    .arg(100 * outcome.worstHandleShare, 0, 'g', 3));
}

std::optional<MarkerFitChoice> MarkerFit::askWithDialog(QWidget* parent, const QString& start) {
    QDialog dialog(parent);
    dialog.setObjectName(QStringLiteral("fitToMarkersDialog"));
    dialog.setWindowTitle(tr("Fit to Markers"));
    auto* layout = new QFormLayout(&dialog);
    auto* pathEdit = new QLineEdit(&dialog);
    pathEdit->setPlaceholderText(tr("lines 'vertex x y z' (0-based vertex, input units)"));
    pathEdit->setMinimumWidth(pathEdit->fontMetrics().horizontalAdvance(pathEdit->placeholderText()) + 24);  // the hint whole
    auto* browse = new QPushButton(tr("Browse..."), &dialog);
    auto* row = new QHBoxLayout;
    row->addWidget(pathEdit, 1);
    row->addWidget(browse);
    layout->addRow(tr("Handles file:"), row);
    auto* method = new QComboBox(&dialog);
    method->addItem(tr("Mesh IK and a thin plate (default)"));
    method->addItem(tr("Weights only, rigid (--rigid)"));
    method->setToolTip(tr("Mesh IK and a thin plate: mesh IK's weights, the handles land exactly, what the components "
                          "cannot reach is carried like a thin plate over the surface (targets in the reference placement). "
                          "Weights only, rigid: the weights and a rigid motion of the whole pose, for markers in a placement "
                          "of their own (motion capture, a scan)"));
    layout->addRow(tr("Method:"), method);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    layout->addRow(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    QObject::connect(browse, &QPushButton::clicked, &dialog, [&]() {
        const QString chosen = QFileDialog::getOpenFileName(&dialog, tr("Handles File"), start,
                                                            tr("Handles (*.txt *.handles);;All files (*)"));
        if (!chosen.isEmpty()) pathEdit->setText(chosen);
    });
    if (dialog.exec() != QDialog::Accepted || pathEdit->text().trimmed().isEmpty()) return std::nullopt;
    return MarkerFitChoice{pathEdit->text().trimmed(), method->currentIndex() == 1};
}

}  // namespace studio
