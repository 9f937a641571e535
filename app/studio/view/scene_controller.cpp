#include "view/scene_controller.h"

#include <QStringList>

#include <QElapsedTimer>
#include <algorithm>

#include <QDir>
#include <QImageReader>
#include <QMetaObject>

#include "sparsedg/fit/local_editor.h"
#include "sparsedg/io/material_textures.h"
#include "view/colour_tables.h"
#include "view/material_palette.h"
#include "view/vtk_view_widget.h"

namespace studio {

QString viewModeLabel(ViewMode mode) {
    switch (mode) {
        case ViewMode::Original: return QObject::tr("Original");
        case ViewMode::Reconstruction: return QObject::tr("Reconstruction");
        case ViewMode::Component: return QObject::tr("Component");
        case ViewMode::EditedPose: return QObject::tr("Edited pose");
    }
    return {};
}

QString viewModeKey(ViewMode mode) {
    switch (mode) {
        case ViewMode::Original: return QStringLiteral("original");
        case ViewMode::Reconstruction: return QStringLiteral("reconstruction");
        case ViewMode::Component: return QStringLiteral("component");
        case ViewMode::EditedPose: return QStringLiteral("edited-pose");
    }
    return {};
}

SceneController::SceneController(VtkViewWidget* view, QObject* parent) : QObject(parent), view_(view) {
    texturePool_.setMaxThreadCount(1);
}

SceneController::~SceneController() { texturePool_.waitForDone(); }

int SceneController::frameCount() const {
    if (sequence_) return sequence_->frameCount();
    if (result_) return result_->frameCount();
    return 0;
}

bool SceneController::isAvailable(ViewMode mode) const {
    switch (mode) {
        case ViewMode::Original: return static_cast<bool>(sequence_);
        case ViewMode::Reconstruction: return static_cast<bool>(result_);
        case ViewMode::Component: return result_ && component_ >= 0 && component_ < result_->componentCount();
        case ViewMode::EditedPose: return static_cast<bool>(result_);
    }
    return false;
}

void SceneController::chooseAvailableMode() {
    if (isAvailable(mode_)) return;
    const ViewMode previous = mode_;
    if (mode_ == ViewMode::Component && isAvailable(ViewMode::EditedPose)) {
        mode_ = ViewMode::EditedPose;
    } else if (isAvailable(ViewMode::Original)) {
        mode_ = ViewMode::Original;
    } else if (isAvailable(ViewMode::Reconstruction)) {
        mode_ = ViewMode::Reconstruction;
    }
    if (mode_ != previous) emit modeChanged(mode_);
}

void SceneController::updateFitBounds() {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1), hi = Eigen::Vector3d::Constant(0);
    const auto add = [&](const std::vector<sdg::Positions>& frames) {
        for (const sdg::Positions& x : frames) {
            if (x.rows() == 0) continue;
            const Eigen::Vector3d a = x.colwise().minCoeff().transpose(), b = x.colwise().maxCoeff().transpose();
            const bool first = (lo.array() > hi.array()).any();
            lo = first ? a : lo.cwiseMin(a);
            hi = first ? b : hi.cwiseMax(b);
        }
    };
    if (sequence_) add(sequence_->frames);
    if (result_) add(result_->reconstruction);
    view_->setFitBounds(lo, hi);
}

void SceneController::setSequence(std::shared_ptr<const sdg::MeshSequence> sequence) {
    sequence_ = std::move(sequence);
    updateFitBounds();
    frame_ = std::clamp(frame_, 0, std::max(0, frameCount() - 1));
    emit availabilityChanged();
    chooseAvailableMode();
    refresh(false);
}

void SceneController::setResult(std::shared_ptr<const ResultBundle> result) {
    result_ = std::move(result);
    updateFitBounds();
    interacting_ = false;
    rest_.resize(0, 3);
    pose_ = sdg::EditedPose{Eigen::VectorXd::Zero(result_ ? result_->componentCount() : 0), {}};
    offered_ = {};
    if (!result_ || component_ >= result_->componentCount()) component_ = -1;
    frame_ = std::clamp(frame_, 0, std::max(0, frameCount() - 1));
    emit availabilityChanged();
    chooseAvailableMode();
    refresh(false);
}

void SceneController::setPose(const sdg::EditedPose& pose) {
    if (!result_ || pose.weights.size() != result_->componentCount() || pose == pose_) return;
    pose_ = pose;
    if (mode_ == ViewMode::EditedPose || mode_ == ViewMode::Component) refresh(true);
}

void SceneController::offerPositions(const sdg::EditedPose& pose, const sdg::Positions& positions, bool settled) {
    if (!result_ || pose.weights.size() != result_->componentCount() || positions.rows() != result_->decomposition->reference.rows()) return;
    offered_ = Offered{pose, positions, settled};
}

void SceneController::setMode(ViewMode mode) {
    if (!isAvailable(mode)) return;
    if (mode_ != mode) {
        mode_ = mode;
        emit modeChanged(mode_);
    }
    refresh(false);
}

void SceneController::setFrame(int frame) {
    const int clamped = std::clamp(frame, 0, std::max(0, frameCount() - 1));
    if (clamped == frame_) return;
    frame_ = clamped;
    emit frameChanged(frame_);
    if (mode_ == ViewMode::Original || mode_ == ViewMode::Reconstruction) refresh(true);
}

void SceneController::setSelectedComponent(int component) {
    if (result_ && (component < -1 || component >= result_->componentCount())) component = -1;
    if (component == component_) return;
    component_ = component;
    emit availabilityChanged();
    chooseAvailableMode();
    if (posesUsed()) refresh(false);
}

void SceneController::setInteracting(bool on) {
    if (on == interacting_) return;
    interacting_ = on;
    if (!on && posesUsed()) refresh(true);
}

sdg::Positions SceneController::editedPose(const sdg::EditedPose& pose) const {
    if (offered_.pose.weights.size() && (offered_.settled || interacting_) && offered_.pose == pose) return offered_.positions;
    return interacting_ ? result_->editor->previewPose(pose) : result_->editor->pose(pose);
}

void SceneController::setLogColours(bool on) {
    if (on == logColours_) return;
    logColours_ = on;
    if (coloured_) refresh(false);
}

void SceneController::setShowMotion(bool on) {
    if (on == showMotion_) return;
    showMotion_ = on;
    refresh(false);
}

void SceneController::setShowMaterials(bool on) {
    if (on == showMaterials_) return;
    showMaterials_ = on;
    refresh(false);
}

void SceneController::setShowTexture(bool on) {
    if (on == showTexture_) return;
    showTexture_ = on;
    refresh(false);
}

void SceneController::loadTextures() {
    const sdg::Surface* s = surface();
    if (s == texturedSurface_) return;
    texturedSurface_ = s;
    texturesSent_ = false;
    textureImages_.clear();
    triangleImage_.resize(0);
    materialImages_.clear();
    const int generation = ++textureGeneration_;
    if (!s || !s->hasTexcoords() || !s->hasMaterials()) return;
    QStringList paths;
    for (const std::string& material : s->materials) {
        materialImages_ << QString::fromStdString(sdg::diffuseTexturePath(*s, material));
        if (!materialImages_.back().isEmpty() && !paths.contains(materialImages_.back())) paths << materialImages_.back();
    }
    if (paths.isEmpty()) return;
    // Read in a worker (images may be large): the view gets them when they are there. The pool
    // is this object's, which waits for it when destroyed, so the call back finds it alive.
    texturePool_.start([this, generation, paths, cache = imageCache_]() {
        QHash<QString, QImage> images;
        QStringList unreadable;
        for (const QString& path : paths) {
            QImage image = cache.value(path);
            if (image.isNull()) {
                QImageReader reader(path);
                image = reader.read();
                if (image.isNull()) {
                    unreadable << tr("%1 (%2)").arg(QDir::toNativeSeparators(path), reader.errorString());
                    continue;
                }
                // As the view's texture takes it (TexturedMesh::build), converted here, not on the GUI thread.
                image = image.convertToFormat(QImage::Format_RGBA8888).mirrored(false, true);
            }
            images.insert(path, image);
        }
        QMetaObject::invokeMethod(this, [this, generation, images, unreadable]() { texturesRead(generation, images, unreadable); },
                                  Qt::QueuedConnection);
    });
}

void SceneController::texturesRead(int generation, const QHash<QString, QImage>& images, const QStringList& unreadable) {
    if (generation != textureGeneration_ || surface() != texturedSurface_) return;  // another input since
    for (auto it = images.begin(); it != images.end(); ++it) imageCache_.insert(it.key(), it.value());
    QHash<QString, int> indexOf;
    std::vector<int> imageOfMaterial;
    for (const QString& path : materialImages_) {
        if (!images.contains(path)) {
            imageOfMaterial.push_back(-1);
            continue;
        }
        if (!indexOf.contains(path)) {
            indexOf.insert(path, static_cast<int>(textureImages_.size()));
            textureImages_ << images.value(path);
        }
        imageOfMaterial.push_back(indexOf.value(path));
    }
    const sdg::Surface& s = *texturedSurface_;
    if (!textureImages_.isEmpty()) {
        triangleImage_.resize(static_cast<Eigen::Index>(s.triangleMaterials.size()));
        for (size_t t = 0; t < s.triangleMaterials.size(); ++t) {
            const int m = s.triangleMaterials[t];
            triangleImage_[static_cast<Eigen::Index>(t)] = m >= 0 ? imageOfMaterial[static_cast<size_t>(m)] : -1;
        }
    }
    if (!unreadable.isEmpty())
        emit textureProblem(tr("Cannot show the texture %1: the mesh is shown without it").arg(unreadable.join(QStringLiteral(", "))));
    emit texturesChanged();
    if (!textureImages_.isEmpty()) refresh(false);
}

const sdg::Surface* SceneController::surface() const {
    if (result_) return &result_->decomposition->surface;
    return sequence_ ? &sequence_->surface : nullptr;
}

bool SceneController::hasMaterials() const {
    const sdg::Surface* s = surface();
    return s && s->hasMaterials();
}

void SceneController::showMaterialColours() {
    const sdg::Surface& s = *surface();
    // Triangles before the first usemtl (group -1) get a group of their own, "(none)".
    const bool ungrouped = std::find(s.triangleMaterials.begin(), s.triangleMaterials.end(), -1) != s.triangleMaterials.end();
    Eigen::VectorXi group(static_cast<Eigen::Index>(s.triangleMaterials.size()));
    const int groups = static_cast<int>(s.materials.size());
    for (size_t i = 0; i < s.triangleMaterials.size(); ++i)
        group(static_cast<Eigen::Index>(i)) = s.triangleMaterials[i] < 0 ? groups : s.triangleMaterials[i];
    const MaterialColours look = materialColours(s);
    QStringList names;
    for (const std::string& name : s.materials) names << QString::fromStdString(name);
    QList<QColor> colours = look.colours;
    if (ungrouped) {
        names << tr("(none)");
        colours << QColor::fromRgbF(static_cast<float>(kMeshGrey), static_cast<float>(kMeshGrey), static_cast<float>(kMeshGrey));
    }
    view_->setCategories(group, names, colours, tr("material"));
    coloured_ = true;
}

void SceneController::showMotionColours() {
    if (rest_.rows() != shown_.rows()) {
        rest_ = result_->poses->pose(Eigen::VectorXd::Zero(pose_.weights.size()));
        restDiagonal_ = (rest_.colwise().maxCoeff() - rest_.colwise().minCoeff()).norm();
    }
    const Eigen::VectorXd moved = (shown_ - rest_).rowwise().norm() / std::max(restDiagonal_, 1e-300);
    motionPeak_ = moved.size() ? moved.maxCoeff() : 0.0;
    // A rest pose still gets a legend: up to 1% of the diagonal (the locality measures' threshold).
    view_->setScalars(moved, VtkViewWidget::ScalarLocation::PerVertex, std::max(motionPeak_, 0.01),
                      logColours_ ? tr("moved / diagonal (log)") : tr("moved / diagonal"),
                      logColours_ ? VtkViewWidget::ColourScale::Logarithmic : VtkViewWidget::ColourScale::Linear);
    coloured_ = true;
}

void SceneController::refresh(bool geometryOnly) {
    if (!isAvailable(mode_)) {
        view_->clearMesh();
        view_->setCaption(QString());
        shown_.resize(0, 3);
        emit shownChanged();
        return;
    }
    const sdg::Triangles& faces = result_ ? result_->decomposition->faces : sequence_->faces;
    const size_t f = static_cast<size_t>(frame_);
    QString caption;
    switch (mode_) {
        case ViewMode::Original: {
            shown_ = sequence_->frames[f];
            QString name = f < sequence_->frameNames.size() ? QString::fromStdString(sequence_->frameNames[f]) : QString();
            name = name.section(QLatin1Char('/'), -1);
            caption = tr("Original, frame %1 / %2  %3").arg(frame_).arg(frameCount() - 1).arg(name);
            break;
        }
        case ViewMode::Reconstruction: {
            shown_ = result_->reconstruction[f];
            caption = tr("Reconstruction, frame %1 / %2").arg(frame_).arg(frameCount() - 1);
            if (result_->hasErrors()) caption += tr("  (E_rms %1, STED_s %2)").arg(result_->ermsPerFrame[f], 0, 'f', 3).arg(result_->stedSpatialPerFrame[f], 0, 'g', 3);
            break;
        }
        case ViewMode::Component: {
            // The component alone, without the edits.
            sdg::EditedPose alone{Eigen::VectorXd::Zero(pose_.weights.size()), {}};
            alone.weights[component_] = pose_.weights[component_];
            QElapsedTimer timer;
            timer.start();
            shown_ = editedPose(alone);
            lastPoseMs_ = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
            const size_t k = static_cast<size_t>(component_);
            caption = tr("Component %1 alone (support %2 %, %3 % at >= 1 % of its peak)")
                          .arg(component_)
                          .arg(100.0 * result_->supportShare[k], 0, 'f', 1)
                          .arg(100.0 * result_->support1pct[k], 0, 'f', 1);
            caption += result_->dead[k] ? tr("\nat weight 1: dead, moves no vertex by 1 % of the diagonal")
                                        : tr("\nat weight 1: moves %1 % of the vertices by > 1 % of the diagonal")
                                              .arg(100.0 * result_->movingShare[k], 0, 'f', 1);
            break;
        }
        case ViewMode::EditedPose: {
            QElapsedTimer timer;
            timer.start();
            shown_ = editedPose(pose_);
            lastPoseMs_ = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
            caption = tr("Edited pose (all %1 components at their weights)").arg(pose_.weights.size());
            if (!pose_.edits.empty()) caption += tr(", %n local edit(s) on top", nullptr, static_cast<int>(pose_.edits.size()));
            break;
        }
    }
    const bool wasShown = view_->hasMesh();
    loadTextures();
    if (!view_->hasTextures()) texturesSent_ = false;  // a new connectivity dropped them
    view_->setMesh(shown_, faces);
    if (!wasShown) view_->resetCamera();
    if (!texturesSent_ && !textureImages_.isEmpty() && surface()->cornerTexcoords.rows() == faces.rows()) {
        view_->setTextures(surface()->texcoords, surface()->cornerTexcoords, textureImages_, triangleImage_);
        texturesSent_ = view_->hasTextures();
    }

    // One colouring at a time, the caption naming it. Precedence: Show what moved (edited pose),
    // then Colour by Material, then the selected component's magnitude |q| (|d| for vertices) in
    // the component view and the edited pose (the region its slider acts on). Materials and
    // magnitudes are set once per selection, not per weight change: a drag only moves vertices.
    const Colouring colouring = currentColouring(faces.rows());
    if (colouring == Colouring::Motion) {
        caption += tr("\ncolour: distance moved from the rest pose");
        if (showMaterials_ && hasMaterials()) caption += tr(" (before Colour by Material)");
    } else if (colouring == Colouring::Materials) {
        const QList<bool> fromKd = materialColours(*surface()).fromKd;
        caption += fromKd.contains(true) ? tr("\ncolour: material groups (the .mtl's Kd where it has one)")
                                         : tr("\ncolour: material groups");
    } else if (colouring == Colouring::Magnitude && mode_ == ViewMode::EditedPose) {
        caption += tr("\ncolour: %1 of component %2").arg(result_->perTriangle() ? QStringLiteral("|q|") : QStringLiteral("|d|")).arg(component_);
    }
    // The texture shows under no colouring; a colouring hides it, and the caption says so.
    const bool texture = showTexture_ && texturesSent_;
    if (texture && colouring == Colouring::None) caption += tr("\ncolour: the texture image (map_Kd)");
    else if (texture && (colouring != Colouring::Magnitude || mode_ == ViewMode::EditedPose)) caption += tr(" (the texture hidden)");
    view_->showTexture(texture);
    view_->setCaption(caption);
    const bool recolour = !geometryOnly || !coloured_ || shownColouring_ != colouring;
    shownColouring_ = colouring;
    if (colouring == Colouring::Motion) {
        showMotionColours();  // every pose: the colours are the motion itself
    } else if (colouring == Colouring::Materials) {
        if (recolour) showMaterialColours();
    } else if (colouring == Colouring::Magnitude) {
        if (recolour) showColours();
    } else if (coloured_ || !geometryOnly) {
        view_->clearScalars();
        coloured_ = false;
    }
    emit shownChanged();
}

SceneController::Colouring SceneController::currentColouring(Eigen::Index triangles) const {
    if (!isAvailable(mode_)) return Colouring::None;
    if (mode_ == ViewMode::EditedPose && showMotion_) return Colouring::Motion;
    if (showMaterials_ && mode_ != ViewMode::Component && hasMaterials() &&
        surface()->triangleMaterials.size() == static_cast<size_t>(triangles))
        return Colouring::Materials;
    if (posesUsed() && component_ >= 0) return Colouring::Magnitude;
    return Colouring::None;
}

void SceneController::showColours() {
    const bool perTriangle = result_->perTriangle();
    const auto location = perTriangle ? VtkViewWidget::ScalarLocation::PerTriangle : VtkViewWidget::ScalarLocation::PerVertex;
    QString title = perTriangle ? QStringLiteral("|q|") : QStringLiteral("|d|");
    if (logColours_) title += tr(" (log)");
    view_->setScalars(result_->magnitudes[static_cast<size_t>(component_)], location,
                      result_->peakMagnitude[static_cast<size_t>(component_)], title,
                      logColours_ ? VtkViewWidget::ColourScale::Logarithmic : VtkViewWidget::ColourScale::Linear);
    coloured_ = true;
}

}  // namespace studio
