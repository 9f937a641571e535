#include "sparsedg/solver/splocs_params.h"

#include <cmath>
#include <string>

#include "sparsedg/core/errors.h"

namespace sdg {

bool usesReferenceSchedule(const SplocsParams& p) {
    return p.componentSolver == ComponentSolver::Admm || (p.componentSolver == ComponentSolver::Automatic && p.compat);
}

void validate(const SplocsParams& p, int elementCount) {
    auto fail = [](const std::string& what) { throw ParameterError(what); };
    if (p.components < 1) fail("K (number of components) must be at least 1, got " + std::to_string(p.components));
    if (p.components > elementCount)
        fail("K = " + std::to_string(p.components) + " is larger than the number of mesh elements (" +
             std::to_string(elementCount) + ")");
    if (!(p.dMin >= 0) || !std::isfinite(p.dMin)) fail("d_min must be a finite number >= 0, got " + std::to_string(p.dMin));
    if (!(p.dMax > p.dMin) || !std::isfinite(p.dMax))
        fail("d_max must be finite and larger than d_min (d_min = " + std::to_string(p.dMin) +
             ", d_max = " + std::to_string(p.dMax) + ")");
    if (!(p.lambda >= 0) || !std::isfinite(p.lambda)) fail("lambda must be a finite number >= 0, got " + std::to_string(p.lambda));
    if (!(p.rho > 0) || !std::isfinite(p.rho)) fail("rho must be a finite number > 0, got " + std::to_string(p.rho));
    if (p.iterations < 1) fail("iterations must be at least 1, got " + std::to_string(p.iterations));
    if (p.admmIterations < 1) fail("ADMM iterations must be at least 1, got " + std::to_string(p.admmIterations));
    if (!(p.tolerance >= 0) || !std::isfinite(p.tolerance))
        fail("tolerance must be a finite number >= 0, got " + std::to_string(p.tolerance));
    if (p.compat && p.componentSolver == ComponentSolver::Fast)
        fail("compat mode runs the reference's exact schedule: the fast component solver cannot be combined with it");
}

}  // namespace sdg
