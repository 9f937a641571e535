#include "document/export_paths.h"

#include <QDir>
#include <QFileInfo>

namespace studio {

void ExportPaths::setInput(const QString& input) {
    if (QDir::cleanPath(input) == QDir::cleanPath(input_)) return;
    input_ = input;
    lastFolder_.clear();  // a new input: start next to it again
}

QString ExportPaths::startFolder() const {
    if (!lastFolder_.isEmpty()) return lastFolder_;
    if (input_.isEmpty()) return QDir::currentPath();
    const QFileInfo info(QDir::cleanPath(input_));
    return info.absolutePath();  // a file's folder; a folder's parent
}

QString ExportPaths::suggestedFile(const QString& what, const QString& extension) const {
    const QFileInfo info(QDir::cleanPath(input_));
    const QString stem = input_.isEmpty() ? QString() : (info.isDir() ? info.fileName() : info.completeBaseName());
    const QString name = stem.isEmpty() ? what + extension : stem + QLatin1Char('-') + what + extension;
    return QDir(startFolder()).filePath(name);
}

void ExportPaths::used(const QString& path) {
    if (!path.isEmpty()) lastFolder_ = QFileInfo(QDir::cleanPath(path)).absolutePath();
}

}  // namespace studio
