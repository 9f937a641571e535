// libFuzzer target for the studio's session file (app/studio/session/session_file.h, Qt's JSON parser):
// parseSessionFile on the bytes, for the result "/fuzz/result.h5". Every input must give either
// null with a reason or a session that keeps its contract (handles on existing vertices with
// finite targets, finite weights, poses of the session's K); an exception, a sanitizer report or
// a broken invariant is a bug. Built only where Qt 6 is found (tests/fuzz/CMakeLists.txt); run with
// tests/fuzz/run_fuzz.sh.
#include <QByteArray>
#include <QString>
#include <cstdint>
#include <cstdlib>

#include "session_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QString problem;
    const auto state = studio::parseSessionFile(bytes, QStringLiteral("/fuzz/result.h5"), QStringLiteral("fuzz.json"), &problem);
    if (!state) {
        if (problem.isEmpty()) std::abort();  // a refusal says why
        return 0;
    }
    if (!state->weights.allFinite()) std::abort();
    for (const studio::PinnedHandle& h : state->handles)
        if (h.vertex < 0 || h.vertex >= state->vertexCount || !h.target.allFinite()) std::abort();
    if (state->poses.componentCount() != state->weights.size()) std::abort();
    for (const sdg::NamedPose& p : state->poses.poses())
        if (p.weights.size() != state->weights.size() || !p.weights.allFinite()) std::abort();
    return 0;
}
