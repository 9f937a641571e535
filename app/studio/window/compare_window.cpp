#include "window/compare_window.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>

#include "jobs/background_job.h"
#include "jobs/job_progress_widget.h"
#include "view/scene_controller.h"
#include "view/vtk_view_widget.h"
#include "sparsedg/pipeline/decompose.h"

namespace studio {

namespace {

// E_rms over all frames from the per-frame values (1000 ||.||_F / sqrt(3 V F)).
double overallErms(const ResultBundle& result) {
    if (result.ermsPerFrame.empty()) return 0.0;
    double sum = 0.0;
    for (double e : result.ermsPerFrame) sum += e * e;
    return std::sqrt(sum / static_cast<double>(result.ermsPerFrame.size()));
}

QString methodLabel(sdg::Method method) {
    return method == sdg::Method::Vertex ? QObject::tr("Vertex SPLOCS (Neumann et al. 2013)")
                                         : QObject::tr("Deformation gradients (Huang et al. 2014)");
}

}  // namespace

CompareWindow::CompareWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
    setObjectName(QStringLiteral("compareWindow"));
    setWindowTitle(tr("Compare methods - SparseDG Studio"));
    resize(1200, 720);
    job_ = new BackgroundJob(this);
    progress_ = new JobProgressWidget(this);
    progress_->follow(job_);

    mode_ = new QComboBox(this);
    mode_->setObjectName(QStringLiteral("compareModeBox"));
    for (ViewMode m : {ViewMode::Original, ViewMode::Reconstruction, ViewMode::Component}) {
        mode_->addItem(viewModeLabel(m), static_cast<int>(m));
    }
    mode_->setCurrentIndex(2);
    frame_ = new QSlider(Qt::Horizontal, this);
    frame_->setObjectName(QStringLiteral("compareFrameSlider"));
    weight_ = new QDoubleSpinBox(this);
    weight_->setRange(-1.0, 2.0);
    weight_->setSingleStep(0.1);
    weight_->setValue(1.0);
    weight_->setToolTip(tr("Weight at which the components are shown"));

    auto* grid = new QGridLayout;
    for (int side = 0; side < 2; ++side) {
        titles_[side] = new QLabel(methodLabel(side == 0 ? sdg::Method::DeformationGradient : sdg::Method::Vertex), this);
        titles_[side]->setStyleSheet(QStringLiteral("font-weight: bold;"));
        titles_[side]->setWordWrap(true);
        views_[side] = new VtkViewWidget(this);
        views_[side]->setObjectName(side == 0 ? QStringLiteral("compareViewDg") : QStringLiteral("compareViewVertex"));
        scenes_[side] = new SceneController(views_[side], this);
        components_[side] = new QSpinBox(this);
        components_[side]->setRange(0, 0);
        components_[side]->setPrefix(tr("component "));
        auto* row = new QHBoxLayout;
        row->addWidget(titles_[side], 1);
        row->addWidget(components_[side]);
        grid->addLayout(row, 0, side);
        grid->addWidget(views_[side], 1, side);
        connect(components_[side], &QSpinBox::valueChanged, this, &CompareWindow::applyControls);
    }
    grid->setRowStretch(1, 1);
    // One camera for both views.
    views_[1]->shareCameraWith(*views_[0]);

    auto* controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("Show"), this));
    controls->addWidget(mode_);
    controls->addWidget(new QLabel(tr("at weight"), this));
    controls->addWidget(weight_);
    controls->addSpacing(12);
    controls->addWidget(new QLabel(tr("Frame"), this));
    controls->addWidget(frame_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(grid, 1);
    layout->addLayout(controls);
    layout->addWidget(progress_);

    connect(mode_, &QComboBox::currentIndexChanged, this, &CompareWindow::applyControls);
    connect(frame_, &QSlider::valueChanged, this, &CompareWindow::applyControls);
    connect(weight_, &QDoubleSpinBox::valueChanged, this, &CompareWindow::applyControls);
    connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
        emit errorReported(tr("Comparison failed"), tr("Comparing the methods on %1 failed:\n%2").arg(QDir::toNativeSeparators(folder_), message));
    });
}

CompareWindow::~CompareWindow() { job_->cancel(); }

void CompareWindow::start(std::shared_ptr<const sdg::MeshSequence> sequence, const QString& folder,
                          const sdg::DecompositionSettings& settings) {
    sequence_ = std::move(sequence);
    folder_ = folder;
    setWindowTitle(tr("Compare methods on %1 - SparseDG Studio").arg(QFileInfo(folder).fileName()));
    for (int side = 0; side < 2; ++side) {
        results_[side].reset();
        scenes_[side]->setSequence(sequence_);
        scenes_[side]->setResult(nullptr);
    }
    frame_->setRange(0, std::max(0, sequence_->frameCount() - 1));
    applyControls();
    std::shared_ptr<const sdg::MeshSequence> input = sequence_;
    job_->start(tr("Decomposing with both methods (K = %1)").arg(settings.solver.components),
                [this, input, settings](const sdg::ProgressCallback& progress) -> BackgroundJob::Continuation {
                    std::shared_ptr<const ResultBundle> out[2];
                    for (int side = 0; side < 2; ++side) {
                        sdg::DecompositionSettings s = settings;
                        s.method = side == 0 ? sdg::Method::DeformationGradient : sdg::Method::Vertex;
                        const std::string prefix = side == 0 ? "deformation gradients" : "vertex SPLOCS";
                        sdg::ProgressCallback labelled = [&progress, prefix](const sdg::ProgressInfo& info) {
                            sdg::ProgressInfo copy = info;
                            copy.message = prefix + (info.message.empty() ? std::string() : ": " + info.message);
                            return progress(copy);
                        };
                        auto decomposition = std::make_shared<const sdg::Decomposition>(sdg::decompose(*input, s, labelled));
                        out[side] = analyseResult(decomposition, input.get(), labelled, /*forEditing=*/false);
                    }
                    return [this, dg = out[0], vertex = out[1]]() {
                        results_[0] = dg;
                        results_[1] = vertex;
                        showResults();
                        emit resultsReady();
                    };
                });
}

void CompareWindow::showResults() {
    for (int side = 0; side < 2; ++side) {
        const ResultBundle& r = *results_[side];
        scenes_[side]->setResult(results_[side]);
        components_[side]->setRange(0, std::max(0, r.componentCount() - 1));
        titles_[side]->setText(tr("%1\nK = %2, E_rms over the frames %3")
                                   .arg(methodLabel(r.decomposition->method()))
                                   .arg(r.componentCount())
                                   .arg(overallErms(r), 0, 'f', 3));
    }
    applyControls();
    views_[0]->resetCamera();
}

void CompareWindow::applyControls() {
    const ViewMode mode = static_cast<ViewMode>(mode_->currentData().toInt());
    weight_->setEnabled(mode == ViewMode::Component);
    for (int side = 0; side < 2; ++side) {
        SceneController* scene = scenes_[side];
        components_[side]->setEnabled(results_[side] && mode == ViewMode::Component);
        if (results_[side]) {
            scene->setSelectedComponent(components_[side]->value());
            scene->setWeights(Eigen::VectorXd::Constant(results_[side]->componentCount(), weight_->value()));
        }
        scene->setFrame(frame_->value());
        scene->setMode(scene->isAvailable(mode) ? mode : ViewMode::Original);
    }
}

}  // namespace studio
