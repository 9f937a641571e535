#include "example_locator.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>

namespace studio {

namespace {

bool holdsFrames(const QString& folder) {
    if (folder.isEmpty()) return false;
    const QDir dir(folder);
    return dir.exists() && !dir.entryList({QStringLiteral("*.obj"), QStringLiteral("*.off"), QStringLiteral("*.ply")}, QDir::Files).isEmpty();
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
