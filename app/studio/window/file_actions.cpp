#include "window/file_actions.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QSettings>
#include <QWidget>
#include <string>
#include <utility>
#include <vector>

#include "document/document.h"
#include "document/file_controller.h"
#include "jobs/background_job.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/result_file.h"
#include "window/sequence_folder_dialog.h"
#include "window/shortcut_table.h"
#include "window/unsaved_work_guard.h"

namespace studio {

namespace {

constexpr int kMaxRecentFiles = 8;
const QString kRecentFilesKey = QStringLiteral("recentFiles");

QString displayName(const QString& path) { return QDir::toNativeSeparators(path); }

QString glbFilter() { return FileActions::tr("glTF binary (*.glb);;glTF JSON + .bin (*.gltf)"); }

}  // namespace

FileActions::FileActions(Document* document, FileController* files, UnsavedWorkGuard* guard, QWidget* dialogParent)
    : QObject(dialogParent), document_(document), files_(files), guard_(guard), parent_(dialogParent) {
    new_ = new QAction(tr("&New"), this);
    new_->setShortcut(QKeySequence::New);
    new_->setToolTip(tr("Close the sequence and the result (asks about unsaved work first)"));
    connect(new_, &QAction::triggered, this,
            [this]() { guard_->proceedWhenSafe(tr("closing it"), [this]() { files_->closeDocument(); }); });
    openSequence_ = action(tr("Open &Sequence Folder..."), QKeySequence::Open, &FileActions::openSequenceFolderDialog);
    addSequence_ = action(tr("&Add Sequence Folder..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A),
                          &FileActions::addSequenceFolderDialog);
    addSequence_->setToolTip(tr("Add a sequence with the same mesh to the training set; the decomposition runs on all"));
    openExample_ = new QAction(tr("Open &Example"), this);
    openExample_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_X));
    connect(openExample_, &QAction::triggered, this,
            [this]() { guard_->proceedWhenSafe(tr("opening the example"), [this]() { files_->openExample(); }); });
    openFile_ = action(tr("Open &File..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), &FileActions::openFileDialog);
    openFile_->setToolTip(tr("Open a result, an animation file or a frame file (its folder)"));
    save_ = action(tr("&Save Result"), QKeySequence::Save, &FileActions::saveResult);
    save_->setToolTip(tr("Save the result and its pose library to its file"));
    saveAs_ = action(tr("Sa&ve Result As..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S),  // QKeySequence::SaveAs is none without a desktop
                      &FileActions::saveResultAs);
    exportPose_ = action(tr("&Export Pose as OBJ..."), QKeySequence(Qt::CTRL | Qt::Key_E), &FileActions::exportPoseDialog);
    exportAnimation_ = action(tr("Export &Animation as OBJ sequence..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
                              &FileActions::exportAnimationDialog);
    // File > Export as glTF: what `sparsedg export -o OUT.glb --components / --animation` writes.
    exportGltfComponents_ = action(tr("&Components as Morph Targets..."), {}, &FileActions::exportGltfComponentsDialog);
    exportGltfComponents_->setToolTip(tr("The rest mesh, one morph target (shape key) per component and the frames' "
                                         "weights as an animation; deformation gradients are linearised"));
    exportGltfAnimation_ = action(tr("Reconstructed &Animation..."), {}, &FileActions::exportGltfAnimationDialog);
    exportGltfAnimation_->setToolTip(tr("The reconstructed frames, exact: one morph target per frame"));
    // The pose library's saved poses, one named morph target each (enabled when there are some).
    exportGltfPoses_ = action(tr("&Pose Library..."), {}, &FileActions::exportGltfPosesDialog);
    exportGltfPoses_->setToolTip(tr("The pose library's poses as named morph targets"));
    exportGltfPoses_->setEnabled(false);
    quit_ = new QAction(tr("&Quit"), this);
    quit_->setShortcut(QKeySequence::Quit);
    quit_->setMenuRole(QAction::QuitRole);
    connect(quit_, &QAction::triggered, parent_, &QWidget::close);

    // The dialogs start next to what is open: the sequence, else the result file.
    connect(files_, &FileController::sequenceOpened, this, [this](const QString& path) { exportPaths_.setInput(path); });
    const auto followResult = [this](const QString& path) {
        exportPaths_.setInput(document_->hasSequence() ? document_->sequenceFolder() : path);
    };
    connect(files_, &FileController::resultOpened, this, followResult);
    connect(files_, &FileController::resultSaved, this, followResult);
    connect(files_, &FileController::importChoiceNeeded, this, &FileActions::askImportChoice);
    connect(guard_, &UnsavedWorkGuard::saveRequested, this, &FileActions::saveResult);

    connect(files_, &FileController::poseExported, this,
            [this](const QString& path) { emit notice(tr("Exported the pose to %1").arg(displayName(path)), 5000); });
    connect(files_, &FileController::animationExported, this, [this](const QString& folder, int frames) {
        emit notice(tr("Exported %1 frames to %2").arg(frames).arg(displayName(folder)), 5000);
    });
    connect(files_, &FileController::poseLibraryExported, this, [this](const QString& folder, int poses) {
        emit notice(tr("Exported %1 poses to %2").arg(poses).arg(displayName(folder)), 5000);
    });
    connect(files_, &FileController::gltfExported, this, [this](const QString& path, int targets, bool exact, double erms) {
        emit notice(exact ? tr("Exported %1 morph targets to %2").arg(targets).arg(displayName(path))
                          : tr("Exported %1 morph targets to %2 (linearised: E_rms %3 against the reconstruction)")
                                .arg(targets)
                                .arg(displayName(path))
                                .arg(erms, 0, 'f', 3),
                    8000);
    });
}

QAction* FileActions::action(const QString& text, const QKeySequence& shortcut, void (FileActions::*slot)()) {
    auto* a = new QAction(text, this);
    if (!shortcut.isEmpty()) a->setShortcut(shortcut);
    connect(a, &QAction::triggered, this, slot);
    return a;
}

void FileActions::addTo(QMenu* file) {
    file->addAction(new_);
    file->addAction(openSequence_);
    file->addAction(addSequence_);
    file->addAction(openExample_);
    file->addAction(openFile_);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    // Help > Keyboard Shortcuts lists the recent files' shortcuts as one row (shortcut_table.h).
    recentMenu_->menuAction()->setProperty(kShortcutSummary, tr("Alt+Shift+1..%1 (the recent files, newest first)").arg(kMaxRecentFiles));
    connect(recentMenu_, &QMenu::aboutToShow, this, &FileActions::rebuildRecentMenu);
    file->addSeparator();
    file->addAction(save_);
    file->addAction(saveAs_);
    file->addAction(exportPose_);
    file->addAction(exportAnimation_);
    QMenu* gltf = file->addMenu(tr("Export as &glTF"));
    gltf->setToolTipsVisible(true);
    gltf->addAction(exportGltfComponents_);
    gltf->addAction(exportGltfAnimation_);
    gltf->addAction(exportGltfPoses_);
    file->addSeparator();
    file->addAction(quit_);
    rebuildRecentMenu();
}

void FileActions::updateEnabled(bool hasSequence, bool hasResult, bool hasPoses) {
    for (QAction* a : {save_, saveAs_, exportPose_, exportAnimation_, exportGltfComponents_, exportGltfAnimation_})
        a->setEnabled(hasResult);
    exportGltfPoses_->setEnabled(hasResult && hasPoses);
    addSequence_->setEnabled(hasSequence);
}

void FileActions::openSequenceFolderDialog() {
    QFileDialog dialog(parent_, FileController::frameFolderDialogTitle(), document_->sequenceFolder());
    configureSequenceFolderDialog(dialog);
    if (dialog.exec() == QDialog::Accepted && !dialog.selectedFiles().isEmpty()) openWhenSafe(dialog.selectedFiles().constFirst(), true);
}

void FileActions::openWhenSafe(const QString& path, bool asSequence) {
    guard_->proceedWhenSafe(tr("opening %1").arg(displayName(QFileInfo(path).fileName())), [this, path, asSequence]() {
        if (asSequence) {
            files_->openSequence(path);
        } else {
            files_->openPath(path);
        }
    });
}

void FileActions::addSequenceFolderDialog() {
    QFileDialog dialog(parent_, tr("Add a sequence to the training set"), document_->sequenceFolder());
    configureSequenceFolderDialog(dialog);
    if (dialog.exec() == QDialog::Accepted && !dialog.selectedFiles().isEmpty())
        files_->addSequence(dialog.selectedFiles().constFirst());
}

void FileActions::openFileDialog() {
    const QString path = QFileDialog::getOpenFileName(parent_, tr("Open a result or an animation"), exportPaths_.startFolder(),
                                                      FileController::openFileFilter());
    if (!path.isEmpty()) openWhenSafe(path);
}

QString FileActions::askSavePath(const QString& title, const QString& what, const QString& extension, const QString& filter) {
    QString path = QFileDialog::getSaveFileName(parent_, title, exportPaths_.suggestedFile(what, extension), filter);
    if (path.isEmpty()) return path;
    if (QFileInfo(path).suffix().isEmpty()) path += extension;
    exportPaths_.used(path);
    return path;
}

QString FileActions::askFolder(const QString& title) {
    const QString folder = QFileDialog::getExistingDirectory(parent_, title, exportPaths_.startFolder());
    exportPaths_.used(folder);
    return folder;
}

void FileActions::saveResult() {
    if (!document_->hasResult()) return;
    if (document_->resultPath().isEmpty()) {
        saveResultAs();
    } else {
        files_->saveResultFile(document_->resultPath());
    }
}

void FileActions::saveResultAs() {
    const QString extension = QString::fromLatin1(sdg::kResultFileExtension);
    QString path;
    if (document_->resultPath().isEmpty()) {
        path = askSavePath(tr("Save the decomposition"), QStringLiteral("result"), extension, FileController::resultFileFilter());
    } else {
        path = QFileDialog::getSaveFileName(parent_, tr("Save the decomposition"), document_->resultPath(),
                                            FileController::resultFileFilter());
        if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += extension;
    }
    if (!path.isEmpty()) files_->saveResultFile(path);
}

void FileActions::exportPoseDialog() {
    const QString obj = QString::fromLatin1(sdg::kObjExtension);
    const QString path = askSavePath(tr("Export the edited pose"), QStringLiteral("pose"), obj, tr("OBJ (*%1)").arg(obj));
    if (!path.isEmpty()) files_->exportPoseObj(path);
}

void FileActions::exportAnimationDialog() {
    const QString folder = askFolder(tr("Export the reconstructed frames to a folder"));
    if (!folder.isEmpty()) files_->exportAnimationObj(folder);
}

void FileActions::exportGltfComponentsDialog() {
    const QString path = askSavePath(tr("Export the components as glTF morph targets"), QStringLiteral("components"),
                                     QStringLiteral(".glb"), glbFilter());
    if (!path.isEmpty()) files_->exportGltf(path, GltfContent::Components);
}

void FileActions::exportGltfAnimationDialog() {
    const QString path = askSavePath(tr("Export the reconstructed animation as glTF"), QStringLiteral("animation"),
                                     QStringLiteral(".glb"), glbFilter());
    if (!path.isEmpty()) files_->exportGltf(path, GltfContent::Animation);
}

void FileActions::exportGltfPosesDialog() {
    if (!document_->hasResult() || document_->poseLibrary().empty()) return;
    const QString path = askSavePath(tr("Export the pose library as glTF morph targets"), QStringLiteral("poses"),
                                     QStringLiteral(".glb"), glbFilter());
    if (path.isEmpty()) return;
    std::vector<std::pair<std::string, sdg::EditedPose>> poses;  // with their local edits
    for (const sdg::NamedPose& pose : document_->poseLibrary().poses()) poses.emplace_back(pose.name, pose.pose());
    files_->exportGltfPoses(path, std::move(poses));
}

void FileActions::exportPoseLibraryToChosenFolder() {
    const QString folder = askFolder(tr("Export every saved pose as OBJ into a folder"));
    if (!folder.isEmpty()) files_->exportPoseLibrary(folder);
}

void FileActions::askImportChoice(const QString& path, const QString& what, const QStringList& choices) {
    auto* dialog = new QInputDialog(parent_);
    dialog->setObjectName(QStringLiteral("importChoiceDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Choose the %1").arg(what));
    dialog->setLabelText(tr("%1 has several; which %2 to open?").arg(displayName(path), what));
    dialog->setComboBoxItems(choices);
    dialog->setComboBoxEditable(false);
    dialog->setModal(false);
    connect(dialog, &QInputDialog::textValueSelected, files_, &FileController::chooseImport);
    dialog->show();
}

QStringList FileActions::recentFiles() const { return QSettings().value(kRecentFilesKey).toStringList(); }

void FileActions::addRecentFile(const QString& path) {
    QSettings store;
    QStringList files = store.value(kRecentFilesKey).toStringList();
    const QString clean = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    files.removeAll(clean);
    files.prepend(clean);
    while (files.size() > kMaxRecentFiles) files.removeLast();
    store.setValue(kRecentFilesKey, files);
    rebuildRecentMenu();
}

void FileActions::rebuildRecentMenu() {
    if (!recentMenu_) return;
    recentMenu_->clear();
    const QStringList files = recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files[i];
        QAction* a = recentMenu_->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(displayName(path)));
        if (i < 9) a->setShortcut(QKeySequence(Qt::ALT | Qt::SHIFT | static_cast<Qt::Key>(Qt::Key_1 + i)));
        connect(a, &QAction::triggered, this, [this, path]() { openWhenSafe(path); });
    }
    if (files.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
    recentMenu_->addSeparator();
    connect(recentMenu_->addAction(tr("Clear")), &QAction::triggered, this, [this]() {
        QSettings().remove(kRecentFilesKey);
        rebuildRecentMenu();
    });
}

}  // namespace studio
