#pragma once
// Poses from a decomposition: weights -> mesh in input units. Factors the reconstruction once.
#include <Eigen/Core>
#include <memory>

#include "sparsedg/decomposition.h"

namespace sdg {

class PoseModel {
public:
    explicit PoseModel(const Decomposition& decomposition);
    ~PoseModel();
    PoseModel(PoseModel&&) noexcept;
    PoseModel& operator=(PoseModel&&) noexcept;

    // Pose for K weights, in input units and the reference placement (centroid of frame 0).
    Positions pose(const Eigen::VectorXd& weights) const;
    // Frame f reproduced from its own weights, in input units (centroid of the original frame 0
    // for deformation gradients, which carry no translation; see frameCentroidTarget).
    Positions frame(int f, const Positions* centroidTarget = nullptr) const;
    // Weights of an unseen frame (input units) by ridge least squares in feature space.
    Eigen::VectorXd fitWeights(const Positions& frameInInputUnits, double ridge = 1e-5) const;

    const Decomposition& decomposition() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sdg
