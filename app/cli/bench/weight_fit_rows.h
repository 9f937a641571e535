#pragma once
// sparsedg bench: the weight fit's rows (drags with 1, 3 and 10 handles, a whole frame).
#include <Eigen/Core>

#include "bench/bench_measurement.h"

namespace sdg {
struct Decomposition;
struct MeshSequence;
class PoseModel;
}  // namespace sdg

namespace sdg::cli::bench {

// Direct manipulation and frame fitting (WeightFit), on the caller's thread count. A drag with
// 1, 3 and 10 handles: the grab sets the handles (one adjoint solve each); every update moves the
// first handle (the vertex the middle frame's pose moves most) a tenth of the way to its place in
// that pose (the others, random vertices, stay), fits
// from the previous weights with
// one Levenberg-Marquardt iteration (the exact Jacobian at the grab, rank-one updates after, the
// exact one again after a failed step) and computes the pose. A whole frame: every vertex a target, from its feature-space fit, as evaluate fits.
void benchWeightFit(const RowInfo& info, const Decomposition& d, const MeshSequence& sequence, const PoseModel& model,
                    const Eigen::VectorXd& w0, int repeats);

}  // namespace sdg::cli::bench
