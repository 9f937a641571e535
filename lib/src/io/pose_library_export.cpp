#include "sparsedg/io/pose_library_export.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/obj_file.h"
#include "sparsedg/io/obj_surface.h"
#include "sparsedg/fit/local_editor.h"

namespace sdg {

namespace {

std::string safeStem(const std::string& name) {
    std::string stem;
    bool meaningful = false;
    for (unsigned char c : name) {
        // Bytes >= 0x80 are UTF-8 sequences: kept whole, so "Lächeln" stays readable.
        const bool unsafe = c < 0x20 || c == 0x7f || std::string("/\\:*?\"<>|").find(static_cast<char>(c)) != std::string::npos;
        stem += unsafe ? '_' : static_cast<char>(c);
        if (!unsafe && (std::isalnum(c) || c >= 0x80)) meaningful = true;
    }
    // No hidden files ("." prefix) and no trailing dots or blanks (refused on some systems).
    while (!stem.empty() && (stem.back() == '.' || stem.back() == ' ')) stem.pop_back();
    while (!stem.empty() && (stem.front() == '.' || stem.front() == ' ')) stem.erase(stem.begin());
    return meaningful && !stem.empty() ? stem : std::string("pose");
}

std::string lowered(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::vector<std::string> poseFileNames(const PoseLibrary& library) {
    std::vector<std::string> names;
    std::set<std::string> taken;  // lower case: case-insensitive file systems
    for (const NamedPose& pose : library.poses()) {
        const std::string stem = safeStem(pose.name);
        std::string candidate = stem + kObjExtension;
        for (int n = 2; taken.count(lowered(candidate)); ++n) candidate = stem + "-" + std::to_string(n) + kObjExtension;
        taken.insert(lowered(candidate));
        names.push_back(candidate);
    }
    return names;
}

std::vector<std::string> exportPoseLibrary(const std::string& folder, const PoseModel& model, const PoseLibrary& library) {
    namespace fs = std::filesystem;
    const Decomposition& d = model.decomposition();
    if (!library.empty() && library.componentCount() != d.componentCount())
        throw ParameterError("the pose library holds poses of " + std::to_string(library.componentCount()) +
                             " weights, the result has K = " + std::to_string(d.componentCount()));
    const fs::path dir = fs::u8path(folder);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw Error("cannot create the folder " + folder + (ec ? ": " + ec.message() : std::string()));
    const std::vector<std::string> names = poseFileNames(library);
    const LocalEditor editor(model);
    std::vector<std::string> written;
    for (int p = 0; p < library.size(); ++p) {
        const NamedPose& pose = library.at(p);
        const std::string path = (dir / fs::u8path(names[static_cast<size_t>(p)])).u8string();
        std::string weights;
        for (Eigen::Index k = 0; k < pose.weights.size(); ++k) {
            char number[32];
            std::snprintf(number, sizeof(number), "%s%.17g", k ? " " : "", pose.weights[k]);
            weights += number;
        }
        const std::string edits = pose.edits.empty() ? std::string() : ", and " + std::to_string(pose.edits.size()) + " local edit(s)";
        writeObj(path, editor.pose(pose.pose()), d.faces, d.surface,
                 "SparseDG pose \"" + pose.name + "\" (" + methodName(d.method()) + ", input units), weights: " + weights + edits);
        written.push_back(path);
    }
    return written;
}

}  // namespace sdg
