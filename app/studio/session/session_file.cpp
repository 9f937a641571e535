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
// 2: the edited pose's and the unsaved poses' local edits ("edits"). Version 1 (no edits) is read too.
constexpr int kVersion = 2;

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

QJsonArray editsJson(const std::vector<sdg::LocalEdit>& edits) {
    QJsonArray array;
    for (const sdg::LocalEdit& e : edits) {
        QJsonObject edit;
        QJsonArray centres;
        for (int c : e.centres) centres.append(c);
        edit[QStringLiteral("centres")] = centres;
        if (!e.holds.empty()) {
            QJsonArray holds;
            for (int h : e.holds) holds.append(h);
            edit[QStringLiteral("holds")] = holds;
        }
        edit[QStringLiteral("radius")] = e.radius;
        edit[QStringLiteral("change")] = numbers(e.change.data(), e.change.size());
        QJsonArray offsets;
        for (Eigen::Index i = 0; i < e.offsets.rows(); ++i) {
            const Eigen::RowVector3d row = e.offsets.row(i);
            offsets.append(numbers(row.data(), 3));
        }
        edit[QStringLiteral("offsets")] = offsets;
        array.append(edit);
    }
    return array;
}

// The edits in `value` (absent: none), or false with `why` when one is malformed or is not an edit
// of K components on `vertices` vertices.
bool readEdits(const QJsonValue& value, Eigen::Index K, int vertices, std::vector<sdg::LocalEdit>& out, QString& why) {
    out.clear();
    if (value.isUndefined()) return true;
    if (!value.isArray()) {
        why = QStringLiteral("\"edits\" is not a list");
        return false;
    }
    const QJsonArray list = value.toArray();
    for (qsizetype i = 0; i < list.size(); ++i) {
        why = QStringLiteral("local edit %1 is malformed").arg(i);
        if (!list[i].isObject()) return false;
        const QJsonObject edit = list[i].toObject();
        sdg::LocalEdit e;
        const QJsonValue centres = edit.value(QStringLiteral("centres"));
        if (!centres.isArray()) return false;
        for (const QJsonValue& c : centres.toArray()) {
            const double d = c.toDouble(-1);
            if (!c.isDouble() || d < 0 || d >= vertices || d != std::floor(d)) return false;
            e.centres.push_back(static_cast<int>(d));
        }
        const QJsonValue holds = edit.value(QStringLiteral("holds"));  // absent: none
        if (!holds.isUndefined()) {
            if (!holds.isArray()) return false;
            for (const QJsonValue& h : holds.toArray()) {
                const double d = h.toDouble(-1);
                if (!h.isDouble() || d < 0 || d >= vertices || d != std::floor(d)) return false;
                e.holds.push_back(static_cast<int>(d));
            }
        }
        const QJsonValue radius = edit.value(QStringLiteral("radius"));
        if (!radius.isDouble()) return false;
        e.radius = radius.toDouble();
        if (!readNumbers(edit.value(QStringLiteral("change")), K, e.change)) return false;
        const QJsonValue offsets = edit.value(QStringLiteral("offsets"));
        if (!offsets.isArray()) return false;
        const QJsonArray rows = offsets.toArray();
        e.offsets.resize(rows.size(), 3);
        for (qsizetype r = 0; r < rows.size(); ++r) {
            Eigen::VectorXd row;
            if (!readNumbers(rows[r], 3, row)) return false;
            e.offsets.row(r) = row.transpose();
        }
        const std::string problem = sdg::localEditProblem(e, K, vertices);
        if (!problem.empty()) {
            why = QStringLiteral("local edit %1: %2").arg(i).arg(QString::fromStdString(problem));
            return false;
        }
        out.push_back(std::move(e));
    }
    why.clear();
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
    root[QStringLiteral("edits")] = editsJson(state.edits);
    QJsonArray handles;
    for (const PinnedHandle& h : state.handles) {
        QJsonObject handle;
        handle[QStringLiteral("vertex")] = h.vertex;
        handle[QStringLiteral("target")] = numbers(h.target.data(), 3);
        if (h.pin) handle[QStringLiteral("pin")] = true;
        handles.append(handle);
    }
    root[QStringLiteral("handles")] = handles;
    if (state.posesUnsaved) {
        QJsonArray poses;
        for (const sdg::NamedPose& p : state.poses.poses()) {
            QJsonObject pose;
            pose[QStringLiteral("name")] = QString::fromStdString(p.name);
            pose[QStringLiteral("weights")] = numbers(p.weights.data(), p.weights.size());
            if (!p.edits.empty()) pose[QStringLiteral("edits")] = editsJson(p.edits);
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
    const int version = root.value(QStringLiteral("version")).toInt();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(kFormat) || version < 1 || version > kVersion)
        return fail(QStringLiteral("%1: not a session file of this version").arg(path));
    auto kept = std::make_shared<SessionState>();
    SessionState& state = *kept;
    state.resultPath = root.value(QStringLiteral("result")).toString();
    if (state.resultPath != cleanAbsolute(resultPath))
        return fail(QStringLiteral("%1: belongs to %2").arg(path, state.resultPath));
    state.vertexCount = root.value(QStringLiteral("vertices")).toInt(-1);
    if (!readNumbers(root.value(QStringLiteral("weights")), -1, state.weights))
        return fail(QStringLiteral("%1: \"weights\" is not a list of numbers").arg(path));
    QString why;
    if (!readEdits(root.value(QStringLiteral("edits")), state.weights.size(), state.vertexCount, state.edits, why))
        return fail(QStringLiteral("%1: %2").arg(path, why));
    const QJsonArray handles = root.value(QStringLiteral("handles")).toArray();
    for (qsizetype i = 0; i < handles.size(); ++i) {
        const QJsonObject handle = handles[i].toObject();
        Eigen::VectorXd target;
        const int vertex = handle.value(QStringLiteral("vertex")).toInt(-1);
        if (vertex < 0 || vertex >= state.vertexCount || !readNumbers(handle.value(QStringLiteral("target")), 3, target))
            return fail(QStringLiteral("%1: handle %2 is malformed").arg(path).arg(i));
        state.handles.push_back({vertex, Eigen::Vector3d(target[0], target[1], target[2]),
                                 handle.value(QStringLiteral("pin")).toBool(false)});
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
        std::vector<sdg::LocalEdit> edits;
        if (!readEdits(pose.value(QStringLiteral("edits")), state.weights.size(), state.vertexCount, edits, why))
            return fail(QStringLiteral("%1: pose %2: %3").arg(path).arg(i).arg(why));
        try {
            state.poses.add(pose.value(QStringLiteral("name")).toString().toStdString(), sdg::EditedPose{weights, std::move(edits)});
        } catch (const sdg::ParameterError& e) {
            return fail(QStringLiteral("%1: pose %2: %3").arg(path).arg(i).arg(QString::fromStdString(e.what())));
        }
    }
    return kept;
}

void removeSessionFile(const QString& resultPath) { QFile::remove(sessionFilePath(resultPath)); }

}  // namespace studio
