#include "document/file_controller.h"

#include <QDir>
#include <QFileInfo>
#include <QStringList>
#include <memory>

#include "jobs/background_job.h"
#include "document/document.h"
#include "startup/example_locator.h"
#include "document/result_bundle.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/gltf/gltf_export.h"
#include "sparsedg/io/animation_export.h"
#include "sparsedg/io/importer.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "sparsedg/io/pose_library_export.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/io/blend_shape_animation.h"
#include "sparsedg/io/training_set.h"
#include "sparsedg/fit/local_editor.h"

namespace studio {

namespace {

QString displayName(const QString& path) { return QDir::toNativeSeparators(path); }

// The folder a loaded result's frames came from, when its frame names say so.
QString sequenceFolderOf(const sdg::Decomposition& decomposition) {
    if (decomposition.frameNames.empty()) return {};
    const QFileInfo first(QString::fromStdString(decomposition.frameNames.front()));
    if (!first.isAbsolute() || !first.exists()) return {};
    return first.absolutePath();
}

QString extensionPatterns(const std::vector<std::string>& extensions) {
    QStringList patterns;
    for (const std::string& e : extensions) patterns << QStringLiteral("*") + QString::fromStdString(e);
    return patterns.join(QLatin1Char(' '));
}

}  // namespace

FileController::FileController(Document* document, QObject* parent)
    : QObject(parent), document_(document), job_(new BackgroundJob(this)) {
    connect(job_, &BackgroundJob::failed, this,
            [this](const QString& message) { emit errorReported(errorTitle_, errorText_ + QLatin1Char('\n') + message); });
}

FileController::~FileController() { job_->cancel(); }

bool FileController::canOpen(const QString& path) {
    const QFileInfo info(path);
    if (info.isDir()) return true;
    const std::string p = path.toStdString();
    return sdg::ImporterRegistry::global().hasExtension(p) || sdg::isResultFile(p);
}

QString FileController::openFileFilter() {
    return QString::fromStdString(sdg::ImporterRegistry::global().fileDialogFilter(tr("Results and animations").toStdString())) +
           QStringLiteral(";;") + resultFileFilter() + QStringLiteral(";;") + tr("All files (*)");
}

QString FileController::resultFileFilter() {
    return tr("SparseDG results (*%1)").arg(QString::fromLatin1(sdg::kResultFileExtension));
}

QString FileController::frameFolderDialogTitle() {
    const sdg::ImporterRegistry& registry = sdg::ImporterRegistry::global();
    for (const sdg::Importer& importer : registry.importers())
        if (importer.readsFolders) return tr("Open a folder of frames (%1)").arg(extensionPatterns(importer.extensions));
    return tr("Open a folder of frames");
}

void FileController::openPath(const QString& path) {
    const QFileInfo info(path);
    const std::string p = path.toStdString();
    if (!info.exists()) {
        emit errorReported(tr("Cannot open"), tr("%1 does not exist.").arg(displayName(path)));
    } else if (!info.isDir() && sdg::isResultFile(p)) {
        openResultFile(path);
    } else if (info.isDir() || sdg::ImporterRegistry::global().hasExtension(p)) {
        // A frame file stands for its folder; the importer says what is wrong with anything else.
        openSequence(QString::fromStdString(sdg::ImporterRegistry::global().sequencePath(p)));
    } else {
        emit errorReported(tr("Cannot open"), tr("%1 is neither a result, a folder of frames nor an animation file (%2).")
                                                  .arg(displayName(path), extensionPatterns(sdg::ImporterRegistry::global().supportedExtensions())));
    }
}

void FileController::openExample() {
    const QString folder = findExampleFolder();
    if (folder.isEmpty()) {
        emit errorReported(tr("Example not found"),
                           tr("The bundled example was not found (looked in %1 and %2).")
                               .arg(QStringLiteral(SPARSEDG_EXAMPLE_INSTALL_DIR), QStringLiteral(SPARSEDG_EXAMPLE_SOURCE_DIR)));
        return;
    }
    openSequence(folder);
}

void FileController::closeDocument() {
    job_->cancel();
    emit aboutToOpen();
    document_->setSequence(nullptr, QString());  // drops the result too
}

void FileController::openSequence(const QString& path, const sdg::ImportOptions& options) {
    const QString absolute = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    emit aboutToOpen();  // a running decomposition's result would belong to the previous sequence
    std::shared_ptr<const ResultBundle> current = document_->result();
    const QString resultPath = document_->resultPath();
    const bool saved = !document_->resultUnsaved();
    errorTitle_ = tr("Could not open the sequence");
    errorText_ = QFileInfo(absolute).isDir() ? tr("Could not open the sequence folder %1:").arg(displayName(absolute))
                                             : tr("Could not open the sequence %1:").arg(displayName(absolute));
    job_->start(tr("Loading %1").arg(displayName(absolute)), [this, absolute, options, current, resultPath, saved](const sdg::ProgressCallback& progress) -> BackgroundJob::Continuation {
        std::shared_ptr<const sdg::MeshSequence> sequence;
        try {
            sequence = std::make_shared<const sdg::MeshSequence>(sdg::loadSequence(absolute.toStdString(), progress, options));
        } catch (const sdg::ImportChoiceError& e) {
            // Not a failure: the window asks which one, then chooseImport opens it again.
            QStringList choices;
            for (const std::string& c : e.choices) choices << QString::fromStdString(c);
            const sdg::ImportChoiceError::Element element = e.element;
            return [this, absolute, options, element, choices]() {
                pendingPath_ = absolute;
                pendingOptions_ = options;
                pendingElement_ = element;
                emit importChoiceNeeded(absolute, element == sdg::ImportChoiceError::Element::Mesh ? tr("mesh") : tr("animation"), choices);
            };
        }
        // A result open for this very mesh stays, with its errors against the new sequence.
        std::shared_ptr<const ResultBundle> reanalysed;
        if (current && matchesSequence(*current->decomposition, *sequence)) {
            reanalysed = analyseResult(current->decomposition, sequence.get(), progress);
        }
        return [this, absolute, sequence, reanalysed, resultPath, saved]() {
            document_->setSequence(sequence, absolute);
            if (reanalysed) document_->setResult(reanalysed, resultPath, saved);
            emit sequenceOpened(absolute);
        };
    });
}

void FileController::chooseImport(const QString& choice) {
    if (pendingPath_.isEmpty()) return;
    sdg::ImportOptions options = pendingOptions_;
    (pendingElement_ == sdg::ImportChoiceError::Element::Mesh ? options.mesh : options.animation) = choice.toStdString();
    const QString path = pendingPath_;
    pendingPath_.clear();
    openSequence(path, options);
}

void FileController::addSequence(const QString& path) {
    if (!document_->hasSequence()) {
        openSequence(path);
        return;
    }
    const QString absolute = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    emit aboutToOpen();  // a running decomposition would be of the smaller set
    std::shared_ptr<const sdg::MeshSequence> current = document_->sequence();
    const QString folder = document_->sequenceFolder();
    errorTitle_ = tr("Could not add the sequence");
    errorText_ = tr("Could not add %1 to the training set:").arg(displayName(absolute));
    job_->start(tr("Loading %1").arg(displayName(absolute)), [this, absolute, current, folder](const sdg::ProgressCallback& progress) -> BackgroundJob::Continuation {
        sdg::MeshSequence added = sdg::loadSequence(absolute.toStdString(), progress);
        // The open set keeps its ranges; a single open sequence becomes the first, named by its folder.
        auto set = std::make_shared<const sdg::MeshSequence>(
            sdg::concatenateSequences({*current, std::move(added)}, {folder.toStdString(), absolute.toStdString()}));
        return [this, absolute, set, folder]() {
            document_->setSequence(set, folder);  // the result, of fewer frames, is dropped
            emit sequenceAdded(absolute);
        };
    });
}

void FileController::openResultFile(const QString& path) {
    const QString absolute = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    emit aboutToOpen();
    std::shared_ptr<const sdg::MeshSequence> currentSequence = document_->sequence();
    job_->start(tr("Opening %1").arg(displayName(absolute)), [this, absolute, currentSequence](const sdg::ProgressCallback& progress) -> BackgroundJob::Continuation {
        auto decomposition = std::make_shared<const sdg::Decomposition>(sdg::loadDecomposition(absolute.toStdString()));
        std::shared_ptr<const sdg::MeshSequence> sequence;
        QString folder;
        if (currentSequence && matchesSequence(*decomposition, *currentSequence)) {
            sequence = currentSequence;
        } else {
            // The frames the result was computed from, when they are still where they were: the
            // inputs of a training set of several, else the folder of the frame names.
            std::vector<std::string> origins;
            for (const sdg::SequenceRange& r : decomposition->sequences) origins.push_back(r.origin);
            folder = origins.empty() ? sequenceFolderOf(*decomposition) : QString::fromStdString(origins.front());
            if (!folder.isEmpty()) {
                try {
                    auto loaded = std::make_shared<const sdg::MeshSequence>(
                        origins.empty() ? sdg::loadSequence(folder.toStdString(), progress) : sdg::loadTrainingSet(origins, progress));
                    if (matchesSequence(*decomposition, *loaded)) sequence = loaded;
                } catch (const sdg::Cancelled&) {
                    throw;
                } catch (const std::exception&) {
                    // Not fatal: the result is shown without its original frames.
                }
            }
        }
        auto bundle = analyseResult(decomposition, sequence.get(), progress);
        const bool newSequence = sequence && sequence != currentSequence;
        return [this, absolute, bundle, sequence, folder, newSequence]() {
            if (newSequence) {
                document_->setSequence(sequence, folder);
            } else if (!sequence && document_->hasSequence()) {
                document_->setSequence(nullptr, QString());  // the open sequence is another mesh
            }
            emit resultSettingsLoaded(bundle->decomposition->settings);
            document_->setResult(bundle, absolute, true);
            emit resultOpened(absolute);
        };
    });
    errorTitle_ = tr("Could not open the result");
    errorText_ = tr("Could not open the result file %1:").arg(displayName(absolute));
}

void FileController::saveResultFile(const QString& path) {
    if (!document_->hasResult()) {
        emit errorReported(tr("Nothing to save"), tr("There is no result to save yet: decompose a sequence first."));
        return;
    }
    const QString absolute = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    std::shared_ptr<const ResultBundle> result = document_->result();
    // The library as it is now; changes made while the file is written stay unsaved.
    auto poses = std::make_shared<const sdg::PoseLibrary>(document_->poseLibrary());
    const int revision = document_->poseRevision();
    job_->start(tr("Saving %1").arg(displayName(absolute)), [this, absolute, result, poses, revision](const sdg::ProgressCallback&) -> BackgroundJob::Continuation {
        sdg::saveDecomposition(absolute.toStdString(), *result->decomposition, *poses);
        return [this, absolute, result, revision]() {
            if (document_->result() == result) document_->markSaved(absolute, revision);
            emit resultSaved(absolute);
        };
    });
    errorTitle_ = tr("Could not save the result");
    errorText_ = tr("Could not save the result to %1:").arg(displayName(absolute));
}

bool FileController::exportPoseObj(const QString& path) {
    if (!document_->hasResult()) {
        emit errorReported(tr("Nothing to export"), tr("There is no result yet: decompose a sequence first."));
        return false;
    }
    const ResultBundle& result = *document_->result();
    try {
        // The pose the view shows settled: the weights and the local edits on top.
        const sdg::Positions pose = result.editor->pose(document_->editedPose());
        QStringList weights;
        for (Eigen::Index k = 0; k < document_->weights().size(); ++k) weights << QString::number(document_->weights()[k], 'g', 17);
        std::string comment = "SparseDG Studio edited pose (" + std::string(sdg::methodName(result.decomposition->method())) +
                              ", input units), weights: " + weights.join(QLatin1Char(' ')).toStdString();
        if (const size_t edits = document_->localEdits().size()) comment += ", " + std::to_string(edits) + " local edit(s) on top";
        sdg::writeObj(path.toStdString(), pose, result.decomposition->faces, result.decomposition->surface, comment);
    } catch (const std::exception& e) {
        emit errorReported(tr("Could not export the pose"),
                           tr("Could not write %1:\n%2").arg(displayName(path), QString::fromStdString(e.what())));
        return false;
    }
    emit poseExported(path);
    return true;
}

int FileController::exportPoseLibrary(const QString& folder) {
    if (!document_->hasResult() || document_->poseLibrary().empty()) {
        emit errorReported(tr("Nothing to export"), tr("The pose library is empty: save a pose first."));
        return -1;
    }
    const QString absolute = QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
    try {
        // On this thread: PoseModel::pose is what the view uses and is not to be shared with a worker.
        const std::vector<std::string> written =
            sdg::exportPoseLibrary(absolute.toStdString(), *document_->result()->poses, document_->poseLibrary());
        emit poseLibraryExported(absolute, static_cast<int>(written.size()));
        return static_cast<int>(written.size());
    } catch (const std::exception& e) {
        emit errorReported(tr("Could not export the poses"),
                           tr("Could not export the pose library to %1:\n%2").arg(displayName(absolute), QString::fromStdString(e.what())));
        return -1;
    }
}

void FileController::exportAnimationObj(const QString& folder) {
    if (!document_->hasResult()) {
        emit errorReported(tr("Nothing to export"), tr("There is no result yet: decompose a sequence first."));
        return;
    }
    const QString absolute = QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
    std::shared_ptr<const ResultBundle> result = document_->result();
    job_->start(tr("Exporting to %1").arg(displayName(absolute)), [this, absolute, result](const sdg::ProgressCallback& progress) -> BackgroundJob::Continuation {
        // The frames the view shows, reproduced by the core's frame rule (analyseResult): the
        // same files as `sparsedg export --animation` writes from the saved result.
        sdg::exportAnimation(absolute.toStdString(), result->decomposition->faces, result->decomposition->surface,
                             result->reconstruction, progress);
        const int frames = result->frameCount();
        return [this, absolute, frames]() { emit animationExported(absolute, frames); };
    });
    errorTitle_ = tr("Could not export the animation");
    errorText_ = tr("Could not export the frames to %1:").arg(displayName(absolute));
}

void FileController::exportGltf(const QString& path, GltfContent content) {
    if (!document_->hasResult()) {
        emit errorReported(tr("Nothing to export"), tr("There is no result yet: decompose a sequence first."));
        return;
    }
    const QString absolute = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    std::shared_ptr<const ResultBundle> result = document_->result();
    job_->start(tr("Exporting to %1").arg(displayName(absolute)), [this, absolute, result, content](const sdg::ProgressCallback& progress) -> BackgroundJob::Continuation {
        // The same rules as `sparsedg export --components / --animation` on the saved result.
        const sdg::BlendShapeAnimation animation =
            content == GltfContent::Components
                ? sdg::componentBlendShapes(*result->poses, sdg::kDefaultFramesPerSecond, progress)
                : sdg::frameBlendShapes(*result->poses, sdg::kDefaultFramesPerSecond, progress);
        sdg::writeGltf(absolute.toStdString(), animation);
        const int targets = animation.targetCount();
        const bool exact = animation.exact;
        const double erms = animation.linearisationErms;
        return [this, absolute, targets, exact, erms]() { emit gltfExported(absolute, targets, exact, erms); };
    });
    errorTitle_ = tr("Could not export glTF");
    errorText_ = tr("Could not export %1:").arg(displayName(absolute));
}

void FileController::exportGltfPoses(const QString& path, std::vector<std::pair<std::string, sdg::EditedPose>> poses) {
    if (!document_->hasResult()) {
        emit errorReported(tr("Nothing to export"), tr("There is no result yet: decompose a sequence first."));
        return;
    }
    const QString absolute = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    std::shared_ptr<const ResultBundle> result = document_->result();
    job_->start(tr("Exporting to %1").arg(displayName(absolute)), [this, absolute, result, poses = std::move(poses)](const sdg::ProgressCallback&) -> BackgroundJob::Continuation {
        const sdg::BlendShapeAnimation animation = sdg::poseBlendShapes(*result->poses, poses);
        sdg::writeGltf(absolute.toStdString(), animation);
        const int targets = animation.targetCount();
        const bool exact = animation.exact;
        return [this, absolute, targets, exact]() { emit gltfExported(absolute, targets, exact, 0.0); };
    });
    errorTitle_ = tr("Could not export glTF");
    errorText_ = tr("Could not export %1:").arg(displayName(absolute));
}

}  // namespace studio
