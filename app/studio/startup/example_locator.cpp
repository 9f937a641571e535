#include "startup/example_locator.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/frame_folder_importer.h"

namespace studio {

namespace {

bool holdsFrames(const QString& folder) {
    if (folder.isEmpty() || !QFileInfo(folder).isDir()) return false;
    try {
        return !sdg::listFrameFiles(folder.toStdString()).empty();
    } catch (const sdg::InputError&) {
        return false;  // no frame files
    }
}

}  // namespace

QString findExampleFolder() {
    QStringList candidates;
    candidates << qEnvironmentVariable("SPARSEDG_EXAMPLE_DIR");
    const QString appDir = QCoreApplication::applicationDirPath();
    const bool inBuildTree = QFileInfo(appDir).canonicalFilePath() == QFileInfo(QStringLiteral(SPARSEDG_BUILD_BIN_DIR)).canonicalFilePath();
    if (inBuildTree) candidates << QStringLiteral(SPARSEDG_EXAMPLE_SOURCE_DIR);
    candidates << QDir(appDir).filePath(QStringLiteral(SPARSEDG_INSTALL_BIN_TO_DATA))
               << QStringLiteral(SPARSEDG_EXAMPLE_INSTALL_DIR) << QStringLiteral(SPARSEDG_EXAMPLE_SOURCE_DIR);
    for (const QString& candidate : candidates) {
        if (holdsFrames(candidate)) return QDir::cleanPath(QFileInfo(candidate).absoluteFilePath());
    }
    return {};
}

}  // namespace studio
