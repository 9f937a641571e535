#include "session/session_file.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <cmath>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"

namespace studio {

namespace {

constexpr const char* kFormat = "sparsedg-studio-session";
constexpr int kVersion = 1;

QString cleanAbsolute(const QString& path) { return QDir::cleanPath(QFileInfo(path).absoluteFilePath()); }

QJsonArray numbers(const double* values, Eigen::Index count) {
    QJsonArray array;
    for (Eigen::Index i = 0; i < count; ++i) array.append(values[i]);
    return array;
}

// The array's numbers, or false when it is not `count` (if >= 0) finite numbers.
bool readNumbers(const QJsonValue& value, Eigen::Index count, Eigen::VectorXd& out) {
    if (!value.isArray()) return false;
    const QJsonArray array = value.toArray();
    if (count >= 0 && array.size() != count) return false;
    out.resize(array.size());
    for (qsizetype i = 0; i < array.size(); ++i) {
        if (!array[i].isDouble() || !std::isfinite(array[i].toDouble())) return false;
        out[i] = array[i].toDouble();
    }
    return true;
}

}  // namespace

QString sessionDirectory() {
    const QString overridden = qEnvironmentVariable("SPARSEDG_STUDIO_SESSION_DIR");
    if (!overridden.isEmpty()) return overridden;
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/sessions");
}

QString sessionFilePath(const QString& resultPath) {
    const QByteArray key = QCryptographicHash::hash(cleanAbsolute(resultPath).toUtf8(), QCryptographicHash::Sha1).toHex();
    return sessionDirectory() + QLatin1Char('/') + QString::fromLatin1(key) + QStringLiteral(".json");
}

void writeSessionFile(const SessionState& state) {
    QJsonObject root;
    root[QStringLiteral("format")] = QString::fromLatin1(kFormat);
    root[QStringLiteral("version")] = kVersion;
    root[QStringLiteral("result")] = cleanAbsolute(state.resultPath);
    root[QStringLiteral("vertices")] = state.vertexCount;
    root[QStringLiteral("weights")] = numbers(state.weights.data(), state.weights.size());
    QJsonArray handles;
    for (const PinnedHandle& h : state.handles) {
        QJsonObject handle;
        handle[QStringLiteral("vertex")] = h.vertex;
        handle[QStringLiteral("target")] = numbers(h.target.data(), 3);
        handles.append(handle);
    }
    root[QStringLiteral("handles")] = handles;
    if (state.posesUnsaved) {
        QJsonArray poses;
        for (const sdg::NamedPose& p : state.poses.poses()) {
            QJsonObject pose;
            pose[QStringLiteral("name")] = QString::fromStdString(p.name);
            pose[QStringLiteral("weights")] = numbers(p.weights.data(), p.weights.size());
            poses.append(pose);
        }
        root[QStringLiteral("poses")] = poses;  // absent: the library is the file's
    }
    const QString path = sessionFilePath(state.resultPath);
    if (!QDir().mkpath(QFileInfo(path).absolutePath()))
        throw sdg::Error("cannot create the session folder " + QFileInfo(path).absolutePath().toStdString());
    sdg::writeFileAtomically(path.toStdString(), QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString());
}

std::shared_ptr<const SessionState> readSessionFile(const QString& resultPath, QString* problem) {
    auto fail = [&](const QString& why) -> std::shared_ptr<const SessionState> {
        if (problem) *problem = why;
        return nullptr;
    };
    if (problem) problem->clear();
    const QString path = sessionFilePath(resultPath);
    QFile file(path);
    if (!file.exists()) return nullptr;
    if (!file.open(QIODevice::ReadOnly)) return fail(QStringLiteral("%1: cannot be read").arg(path));
    return parseSessionFile(file.readAll(), resultPath, path, problem);
}

std::shared_ptr<const SessionState> parseSessionFile(const QByteArray& bytes, const QString& resultPath, const QString& path,
                                                     QString* problem) {
    auto fail = [&](const QString& why) -> std::shared_ptr<const SessionState> {
        if (problem) *problem = why;
        return nullptr;
    };
    if (problem) problem->clear();
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError || !document.isObject())
        return fail(QStringLiteral("%1: not a session file (%2)").arg(path, error.errorString()));
    const QJsonObject root = document.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(kFormat) ||
        root.value(QStringLiteral("version")).toInt() != kVersion)
        return fail(QStringLiteral("%1: not a session file of this version").arg(path));
    auto kept = std::make_shared<SessionState>();
    SessionState& state = *kept;
    state.resultPath = root.value(QStringLiteral("result")).toString();
    if (state.resultPath != cleanAbsolute(resultPath))
        return fail(QStringLiteral("%1: belongs to %2").arg(path, state.resultPath));
    state.vertexCount = root.value(QStringLiteral("vertices")).toInt(-1);
    if (!readNumbers(root.value(QStringLiteral("weights")), -1, state.weights))
        return fail(QStringLiteral("%1: \"weights\" is not a list of numbers").arg(path));
    const QJsonArray handles = root.value(QStringLiteral("handles")).toArray();
    for (qsizetype i = 0; i < handles.size(); ++i) {
        const QJsonObject handle = handles[i].toObject();
        Eigen::VectorXd target;
        const int vertex = handle.value(QStringLiteral("vertex")).toInt(-1);
        if (vertex < 0 || vertex >= state.vertexCount || !readNumbers(handle.value(QStringLiteral("target")), 3, target))
            return fail(QStringLiteral("%1: handle %2 is malformed").arg(path).arg(i));
        state.handles.push_back({vertex, Eigen::Vector3d(target[0], target[1], target[2])});
    }
    const QJsonValue poses = root.value(QStringLiteral("poses"));
    state.posesUnsaved = poses.isArray();
    state.poses = sdg::PoseLibrary(static_cast<int>(state.weights.size()));
    const QJsonArray list = poses.toArray();
    for (qsizetype i = 0; i < list.size(); ++i) {
        const QJsonObject pose = list[i].toObject();
        Eigen::VectorXd weights;
        if (!readNumbers(pose.value(QStringLiteral("weights")), state.weights.size(), weights))
            return fail(QStringLiteral("%1: pose %2 does not have %3 weights").arg(path).arg(i).arg(state.weights.size()));
        try {
            state.poses.add(pose.value(QStringLiteral("name")).toString().toStdString(), weights);
        } catch (const sdg::ParameterError& e) {
            return fail(QStringLiteral("%1: pose %2: %3").arg(path).arg(i).arg(QString::fromStdString(e.what())));
        }
    }
    return kept;
}

void removeSessionFile(const QString& resultPath) { QFile::remove(sessionFilePath(resultPath)); }

}  // namespace studio
