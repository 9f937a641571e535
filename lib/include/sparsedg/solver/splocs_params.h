#pragma once
// The SPLOCS solver's parameters and result (docs/method.md section 5): plain data, shared by the
// whole solver (splocs_solver.h), its stages (splocs_stages.h) and the component step.
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace sdg {

enum class WeightConstraint {
    NonNegative,  // 0 <= W <= 1, max_t W_tk = 1 (paper eq. 18, first option; the reference's default)
    Signed,       // max_t |W_tk| = 1
    // The decomposition's default: Signed for deformation gradients, NonNegative for vertex
    // SPLOCS and the paper's mode (DecompositionSettings::solverParams resolves it; the solver
    // itself takes only the two above).
    Automatic,
};

// How the component (C) sub-problem is solved each outer iteration.
enum class ComponentSolver {
    Automatic,  // Admm in compat mode, Fast otherwise
    Admm,       // the reference schedule: admmIterations ADMM steps (penalty rho), double precision
    Fast,       // half the ADMM steps, over-relaxed, single-precision products, and a centre update
                // that never raises the objective; ends lower than Admm on every case measured
};

struct SplocsParams {
    int components = 50;           // K
    double dMin = 0.1;             // support radius below which there is no penalty (normalised units)
    double dMax = 0.7;             // support radius beyond which the penalty is full (normalised units)
    double lambda = 2.0;           // sparsity weight, in the space scaled by 1/std(X)
    double rho = 10.0;             // ADMM penalty
    int iterations = 10;           // outer iterations (upper bound when tolerance > 0)
    int admmIterations = 10;       // ADMM steps per component update
    double tolerance = 0.0;        // stop when the objective falls by less than this, relative; 0 = never
    WeightConstraint constraint = WeightConstraint::NonNegative;
    bool compat = false;           // reproduce the reference implementation step by step (its defects included)
    ComponentSolver componentSolver = ComponentSolver::Automatic;
    // Connected supports (beyond the paper; needs the element adjacency): once the components have
    // converged, an element where a component reaches 1% of its peak but outside the heaviest
    // connected region of such elements is an island, penalised prohibitively from then on (while
    // the centre stays),
    // so a component cannot take up a distant region whose motion merely correlates with its own.
    bool connectedSupports = false;
};

// True when the component step runs the reference schedule (Admm, or Automatic in compat mode).
bool usesReferenceSchedule(const SplocsParams& params);

// Throws ParameterError naming the parameter when a value is invalid for `elementCount` elements.
void validate(const SplocsParams& params, int elementCount);

// Distances (normalised units) from one element to every element; +inf where unreachable.
using ElementDistances = std::function<const Eigen::VectorXd&(int element)>;

struct SplocsResult {
    Eigen::MatrixXd weights;          // F x K
    Eigen::MatrixXd components;       // K x (blockSize * elements), in the units of the input X
    Eigen::MatrixXd penalties;        // K x elements, the final per-element Lambda (scaled space)
    std::vector<int> centres;         // K support centres (element index)
    std::vector<double> objective;    // objective after each outer iteration (scaled space)
    double dataScale = 1.0;           // the 1/std(X) factor applied before solving
    int iterationsRun = 0;
};

}  // namespace sdg
