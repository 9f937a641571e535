#pragma once
// The SPLOCS solver as a staged object: solveSplocs (splocs_solver.h) runs the stages in order;
// benchmarks and tests drive them one by one on one state (copies are cheap to branch from).
//
// Memory: the solver keeps a reference to the caller's unscaled X (F x bN) and folds the scale
// s = 1/std(X) into every product, and it never forms the F x bN residual R = sX - WC:
// - the weight step needs P = R C^T = s X C^T - W (C C^T) and the Gram matrix C C^T (K x K); its
//   Gauss-Seidel pass then works on F x K and K x K matrices only;
// - the objective's ||sX - WC||^2 = s^2 ||X||^2 - 2 <W, s X C^T> + <W^T W, C C^T>;
// - the initialisation keeps the per-element residual energies up to date instead of R.
// Both products exploit the sparsity of C (zero blocks outside the supports).
#include <Eigen/Core>
#include <vector>

#include "sparsedg/solver/component_step.h"
#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/solver/splocs_params.h"

namespace sdg {

class SplocsSolver {
public:
    // X and distances must outlive the solver (it keeps references; copies share them).
    // `adjacency` (needed by params.connectedSupports only) must outlive the solver too.
    SplocsSolver(const Eigen::MatrixXd& X, int blockSize, const ElementDistances& distances, const SplocsParams& params,
                 const ProgressCallback& progress = {}, const ElementAdjacency* adjacency = nullptr);

    // The whole schedule: initialise, then outer iterations (weights, Lambda, components).
    SplocsResult run();

    // Stages.
    void initialise();        // greedy initialisation; also updates the products
    void updateWeights();     // one Gauss-Seidel pass over the weight columns (needs current products)
    void updateLambda();      // per-element penalties from each component's current centre (and islands)
    void updateComponents();  // the C sub-problem (ADMM or Fast), then the products
    void updateProducts();    // s X C^T and C C^T for the current C
    double objective() const; // ||sX - WC||^2 + sum Lambda ||c|| (needs current products)
    SplocsResult result() const;
    // Switches the component solver (benchmarks run both on one state).
    void setComponentSolver(ComponentSolver solver) {
        p_.componentSolver = solver;
        step_ = ComponentStep(p_);
    }

    const Eigen::MatrixXd& weights() const { return W_; }
    const Eigen::MatrixXd& components() const { return C_; }  // scaled space
    const Eigen::MatrixXd& lambda() const { return Lambda_; }
    const ComponentStep& componentStep() const { return step_; }
    double dataScale() const { return scale_; }
    int blockSize() const { return b_; }
    int elementCount() const { return n_; }
    int frameCount() const { return f_; }
    int componentCount() const { return k_; }

private:
    void markIslands(const Eigen::MatrixXd& blockNorm, const std::vector<double>& best);

    const Eigen::MatrixXd& X_;  // unscaled
    SplocsParams p_;
    int b_, n_, f_, k_;
    const ElementDistances& distances_;
    ProgressCallback progress_;
    double scale_ = 1.0;
    double dataNormSq_ = 0;  // ||s X||^2
    double noiseFloor_ = 0;
    Eigen::MatrixXd W_, C_, U_, Lambda_;
    Eigen::MatrixXd XCt_;    // s X C^T, F x K
    Eigen::MatrixXd gramC_;  // C C^T, K x K
    Eigen::RowVectorXd wtR_;  // initialisation: w^T R for the current component
    std::vector<int> centres_;
    // Connected supports: per component (row), the elements found to be islands, and the centre
    // they were found for (a moved centre starts afresh).
    const ElementAdjacency* adjacency_ = nullptr;
    Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> islands_;
    std::vector<int> islandCentres_;
    bool islandsActive_ = false;  // islands are looked for (from convergence on, see run())
    bool islandsGrew_ = false;    // the last updateLambda found new islands
    std::vector<double> objectives_;
    int iterationsRun_ = 0;
    ComponentStep step_;
};

}  // namespace sdg
