#pragma once
// A pose beyond the component weights: the weights, then local edits (fit/local_editor.h) in the
// order they were made. Plain data, for the pose library, the result file and the studio.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// A change of the weights felt only near some vertices, fading out with the geodesic distance
// from them (fit/local_editor.h has the rule).
struct LocalEdit {
    std::vector<int> centres;  // 0-based vertices the distance is measured from (the moved handles)
    double radius = 0;         // share of the rest pose's bounding-box diagonal, > 0
    Eigen::VectorXd change;    // K weight changes, felt fully at the centres
    // Vertices the edit held where they were (pinned handles): they do not widen the falloff, and
    // their offsets count only inside it.
    std::vector<int> holds;
    // What the components cannot do: one offset per centre, then per hold (input units; empty =
    // none), each the displacement at its vertex, carried harmonically over the region the edit
    // reaches (its border held still) and added to the pose (fit/local_editor.h; a hold outside
    // the region cannot move). Edits stored before issue 30 item 3 held kernel coefficients here:
    // with one centre and no hold the handle lands where it did, the bump between differs.
    Positions offsets;

    bool operator==(const LocalEdit& o) const {
        return centres == o.centres && holds == o.holds && radius == o.radius && change.size() == o.change.size() &&
               change == o.change &&
               offsets.rows() == o.offsets.rows() && (offsets.rows() == 0 || offsets == o.offsets);
    }
    bool operator!=(const LocalEdit& o) const { return !(*this == o); }
};

struct EditedPose {
    Eigen::VectorXd weights;
    std::vector<LocalEdit> edits;

    bool operator==(const EditedPose& o) const {
        return weights.size() == o.weights.size() && weights == o.weights && edits == o.edits;
    }
    bool operator!=(const EditedPose& o) const { return !(*this == o); }
};

// Why `edit` cannot be an edit of K components (empty if it can): the change's size, a
// non-finite number, a radius not > 0, a negative centre or hold (or, given the mesh's vertex
// count, one beyond it), offsets that are not one per centre and hold.
std::string localEditProblem(const LocalEdit& edit, Eigen::Index K, Eigen::Index vertices = -1);

}  // namespace sdg
