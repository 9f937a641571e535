#pragma once
// What one component does to the mesh on its own: the displacement of every vertex when it alone
// is posed at weight 1, as the studio's edited pose shows it. The locality measures
// (evaluation/locality.h) and the choice of lambda by validation (pipeline/lambda_choice.h) both
// read it.
#include <Eigen/Core>

namespace sdg {

class PoseModel;

// |x_k - x_0| per vertex, input units: x_k is PoseModel::pose with weight 1 on component k and 0
// on all others (reference placement, as the studio's "Edited pose"), x_0 the pose at weights 0.
// Throws ParameterError for a k out of range.
Eigen::VectorXd componentDisplacement(const PoseModel& model, int k);

// Bounding-box diagonal of the pose at weights 0 (input units): the rest mesh.
double restDiagonal(const PoseModel& model);

// Share of vertices that `displacement` moves by more than `threshold` (0 for an empty mesh).
double movedShare(const Eigen::VectorXd& displacement, double threshold);

}  // namespace sdg
