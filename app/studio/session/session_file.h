#pragma once
// The studio's session file of one result: what a crash or kill would otherwise lose (the edited
// pose's weights and local edits, the pinned handles and the pose library, with its poses' edits,
// when it has unsaved changes). Version 2; version 1 files (before local edits) are read too. One JSON file
// per result path, in sessionDirectory(); written atomically (sdg::writeFileAtomically).
// Numbers are written with the shortest representation that reads back bit for bit.
#include <QByteArray>
#include <QString>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "editing/pinned_handle.h"
#include "sparsedg/core/pose_library.h"

namespace studio {

struct SessionState {
    QString resultPath;  // absolute, clean
    int vertexCount = 0;  // of the result, to refuse a session of another result at that path
    Eigen::VectorXd weights;
    std::vector<sdg::LocalEdit> edits;  // the edited pose's, on top of the weights
    std::vector<PinnedHandle> handles;
    bool posesUnsaved = false;  // `poses` is meaningful only then
    sdg::PoseLibrary poses;
};

// $SPARSEDG_STUDIO_SESSION_DIR when set (tests and scripted runs keep theirs apart), else
// <QStandardPaths::AppDataLocation>/sessions.
QString sessionDirectory();
// The session file of a result: <directory>/<SHA-1 of its absolute path>.json.
QString sessionFilePath(const QString& resultPath);

// Throws sdg::Error naming the file when it cannot be written.
void writeSessionFile(const SessionState& state);
// The session of `resultPath`, if there is one. A damaged file or one for another result gives
// null with `problem` saying why; a missing file gives null and an empty problem.
std::shared_ptr<const SessionState> readSessionFile(const QString& resultPath, QString* problem = nullptr);
void removeSessionFile(const QString& resultPath);
// What readSessionFile does with the file's bytes (the session-file fuzzer of tests/fuzz calls
// it): the session of `resultPath`, or null with `problem` saying why; `path` names the file.
std::shared_ptr<const SessionState> parseSessionFile(const QByteArray& bytes, const QString& resultPath, const QString& path,
                                                     QString* problem = nullptr);

}  // namespace studio
