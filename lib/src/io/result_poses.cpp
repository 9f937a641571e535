// The pose library's part of a result file (io/result_file.cpp has the layout: /poses and the
// optional /poses/edit_* datasets of the poses' local edits).
#include "result_poses.h"

#include <cstdint>
#include <string>
#include <vector>

#include "sparsedg/core/edited_pose.h"
#include "sparsedg/core/errors.h"

namespace sdg {

using hdf5::Reader;
using hdf5::RowMatrix;
using hdf5::shapeText;
using hdf5::toMatrix;
using hdf5::Writer;

// The optional /poses/edit_* datasets: each pose's local edits (absent: none), checked against the
// P poses, K components and V vertices.
namespace {

std::vector<std::vector<LocalEdit>> readPoseEdits(const Reader& in, hsize_t P, hsize_t K, hsize_t V) {
    std::vector<std::vector<LocalEdit>> edits(static_cast<size_t>(P));
    if (!in.exists("/poses/edit_pose")) return edits;
    const auto poseDims = in.shape("/poses/edit_pose", H5T_INTEGER);
    if (poseDims.size() != 1) in.fail("dataset /poses/edit_pose has shape " + shapeText(poseDims) + ", expected L");
    const hsize_t L = poseDims[0];
    in.expectShape("/poses/edit_radius", in.shape("/poses/edit_radius", H5T_FLOAT), {L}, "L");
    in.expectShape("/poses/edit_change", in.shape("/poses/edit_change", H5T_FLOAT), {L, K}, "L x K");
    in.expectShape("/poses/edit_centre_counts", in.shape("/poses/edit_centre_counts", H5T_INTEGER), {L}, "L");
    std::vector<hsize_t> dims;
    const std::vector<int64_t> owner = in.integers("/poses/edit_pose", &dims);
    const std::vector<double> radius = in.doubles("/poses/edit_radius", &dims);
    const RowMatrix change = toMatrix(in.doubles("/poses/edit_change", &dims), L, K);
    const std::vector<int64_t> counts = in.integers("/poses/edit_centre_counts", &dims);
    std::vector<int64_t> holdCounts(static_cast<size_t>(L), 0);
    if (in.exists("/poses/edit_hold_counts")) {
        in.expectShape("/poses/edit_hold_counts", in.shape("/poses/edit_hold_counts", H5T_INTEGER), {L}, "L");
        holdCounts = in.integers("/poses/edit_hold_counts", &dims);
    }
    hsize_t N = 0;
    for (hsize_t l = 0; l < L; ++l) {
        if (counts[l] < 1)
            in.fail("dataset /poses/edit_centre_counts: edit " + std::to_string(l) + " has " + std::to_string(counts[l]) +
                    " centres, expected at least 1");
        if (holdCounts[l] < 0)
            in.fail("dataset /poses/edit_hold_counts: edit " + std::to_string(l) + " holds " + std::to_string(holdCounts[l]) +
                    " vertices");
        N += static_cast<hsize_t>(counts[l] + holdCounts[l]);
    }
    in.expectShape("/poses/edit_centres", in.shape("/poses/edit_centres", H5T_INTEGER), {N},
                   "N (the sum of the centre and hold counts)");
    in.expectShape("/poses/edit_offsets", in.shape("/poses/edit_offsets", H5T_FLOAT), {N, 3}, "N x 3");
    const std::vector<int64_t> centres = in.integers("/poses/edit_centres", &dims);
    const RowMatrix offsets = toMatrix(in.doubles("/poses/edit_offsets", &dims), N, 3);
    hsize_t next = 0;
    int64_t previous = 0;
    for (hsize_t l = 0; l < L; ++l) {
        const std::string which = "/poses: edit " + std::to_string(l);
        if (owner[l] < previous || owner[l] >= static_cast<int64_t>(P))
            in.fail(which + " belongs to pose " + std::to_string(owner[l]) + ", expected " + std::to_string(previous) + ".." +
                    std::to_string(static_cast<int64_t>(P) - 1) + " (non-decreasing)");
        previous = owner[l];
        LocalEdit edit;
        edit.radius = radius[l];
        edit.change = change.row(static_cast<Eigen::Index>(l)).transpose();
        edit.offsets.resize(counts[l] + holdCounts[l], 3);
        for (int64_t j = 0; j < counts[l] + holdCounts[l]; ++j, ++next) {
            const int64_t c = centres[next];
            if (c < 0 || static_cast<hsize_t>(c) >= V)
                in.fail(which + ": vertex " + std::to_string(c) + " is not one of the " + std::to_string(V) + " vertices");
            (j < counts[l] ? edit.centres : edit.holds).push_back(static_cast<int>(c));
            edit.offsets.row(j) = offsets.row(static_cast<Eigen::Index>(next));
        }
        const std::string problem = localEditProblem(edit, static_cast<Eigen::Index>(K), static_cast<Eigen::Index>(V));
        if (!problem.empty()) in.fail(which + ": " + problem);
        edits[static_cast<size_t>(owner[l])].push_back(std::move(edit));
    }
    return edits;
}

// The optional group /poses (absent: an empty library of K weights per pose).
}  // namespace

PoseLibrary readPoseLibrary(const Reader& in, hsize_t K, hsize_t V) {
    PoseLibrary poses(static_cast<int>(K));
    if (!in.exists("/poses")) return poses;
    const auto nameDims = in.shape("/poses/names", H5T_STRING);
    if (nameDims.size() != 1) in.fail("dataset /poses/names has shape " + shapeText(nameDims) + ", expected P");
    const hsize_t P = nameDims[0];
    in.expectShape("/poses/weights", in.shape("/poses/weights", H5T_FLOAT), {P, K}, "P x K");
    std::vector<hsize_t> dims;
    const std::vector<std::string> names = in.strings("/poses/names", &dims);
    const RowMatrix weights = toMatrix(in.doubles("/poses/weights", &dims), P, K);
    const std::vector<std::vector<LocalEdit>> edits = readPoseEdits(in, P, K, V);
    for (hsize_t p = 0; p < P; ++p) {
        try {
            poses.add(names[static_cast<size_t>(p)],
                      EditedPose{weights.row(static_cast<Eigen::Index>(p)).transpose(), edits[static_cast<size_t>(p)]});
        } catch (const ParameterError& e) {
            in.fail("/poses: pose " + std::to_string(p) + ": " + e.what());
        }
    }
    return poses;
}

// The poses' local edits as /poses/edit_* (nothing when no pose has any).
void writePoseEdits(Writer& out, const PoseLibrary& poses, hsize_t K) {
    std::vector<int32_t> owner, counts, holdCounts, centres;
    bool anyHolds = false;
    std::vector<double> radius, change, offsets;
    for (int p = 0; p < poses.size(); ++p)
        for (const LocalEdit& edit : poses.at(p).edits) {
            owner.push_back(p);
            radius.push_back(edit.radius);
            for (Eigen::Index k = 0; k < edit.change.size(); ++k) change.push_back(edit.change(k));
            counts.push_back(static_cast<int32_t>(edit.centres.size()));
            holdCounts.push_back(static_cast<int32_t>(edit.holds.size()));
            anyHolds = anyHolds || !edit.holds.empty();
            std::vector<int> points = edit.centres;
            points.insert(points.end(), edit.holds.begin(), edit.holds.end());
            for (size_t j = 0; j < points.size(); ++j) {
                centres.push_back(points[j]);
                for (int axis = 0; axis < 3; ++axis)
                    offsets.push_back(edit.offsets.rows() ? edit.offsets(static_cast<Eigen::Index>(j), axis) : 0.0);
            }
        }
    if (owner.empty()) return;
    const hsize_t L = owner.size(), N = centres.size();
    out.int32s("/poses/edit_pose", {L}, owner.data());
    out.doubles("/poses/edit_radius", {L}, radius.data());
    out.doubles("/poses/edit_change", {L, K}, change.data());
    out.int32s("/poses/edit_centre_counts", {L}, counts.data());
    out.int32s("/poses/edit_centres", {N}, centres.data());
    out.doubles("/poses/edit_offsets", {N, 3}, offsets.data());
    if (anyHolds) out.int32s("/poses/edit_hold_counts", {L}, holdCounts.data());
}

}  // namespace sdg
