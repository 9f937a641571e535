#include "result_consistency.h"

#include "sparsedg/core/edited_pose.h"
#include "sparsedg/core/sequence_ranges.h"
#include "sparsedg/core/surface.h"

namespace sdg {

std::string resultInconsistency(const Decomposition& d) {
    const Eigen::Index V = d.reference.rows(), M = d.faces.rows();
    const Eigen::Index E = d.elementCount(), b = d.blockSize();
    const Eigen::Index F = d.solution.weights.rows(), K = d.solution.weights.cols();
    for (Eigen::Index t = 0; t < M; ++t)
        for (int j = 0; j < 3; ++j)
            if (d.faces(t, j) < 0 || d.faces(t, j) >= V)
                return "/mesh/faces: triangle " + std::to_string(t) + " refers to vertex " + std::to_string(d.faces(t, j)) +
                       " of " + std::to_string(V);
    if (d.settings.solver.components != K)
        return "attribute K = " + std::to_string(d.settings.solver.components) + " but /weights has " +
               std::to_string(K) + " columns";
    if (d.solution.components.rows() != K || d.solution.components.cols() != b * E)
        return "/components is " + std::to_string(d.solution.components.rows()) + " x " +
               std::to_string(d.solution.components.cols()) + ", expected K x (b * elements) = " + std::to_string(K) +
               " x " + std::to_string(b * E);
    if (d.solution.penalties.rows() != K || d.solution.penalties.cols() != E)
        return "/lambda is " + std::to_string(d.solution.penalties.rows()) + " x " + std::to_string(d.solution.penalties.cols()) +
               ", expected K x elements = " + std::to_string(K) + " x " + std::to_string(E);
    if (static_cast<Eigen::Index>(d.solution.centres.size()) != K)
        return "/centres has " + std::to_string(d.solution.centres.size()) + " entries, expected K = " + std::to_string(K);
    for (size_t k = 0; k < d.solution.centres.size(); ++k)
        if (d.solution.centres[k] < 0 || d.solution.centres[k] >= E)
            return "/centres: centre " + std::to_string(d.solution.centres[k]) + " of component " + std::to_string(k) +
                   " is not one of the " + std::to_string(E) + " elements";
    if (!d.frameNames.empty() && static_cast<Eigen::Index>(d.frameNames.size()) != F)
        return "/frames/names has " + std::to_string(d.frameNames.size()) + " entries, expected F = " + std::to_string(F);
    if (!d.frameMotions.empty() && static_cast<Eigen::Index>(d.frameMotions.size()) != F)
        return "/frames/motions has " + std::to_string(d.frameMotions.size()) + " frames, expected F = " +
               std::to_string(F);
    const std::string sequences = rangeInconsistency(d.sequences, static_cast<int>(F));
    if (!sequences.empty()) return "/sequences: " + sequences;
    return surfaceInconsistency(d.surface, V, d.faces);
}

std::string resultPoseLibraryInconsistency(const PoseLibrary& poses, Eigen::Index K, Eigen::Index V) {
    if (poses.empty()) return {};
    if (poses.componentCount() != K)
        return "/poses holds poses of " + std::to_string(poses.componentCount()) + " weights, expected K = " + std::to_string(K);
    for (const NamedPose& pose : poses.poses())
        for (const LocalEdit& edit : pose.edits) {
            const std::string problem = localEditProblem(edit, K, V);
            if (!problem.empty()) return "/poses: pose \"" + pose.name + "\": " + problem;
        }
    return {};
}

}  // namespace sdg
