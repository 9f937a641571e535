// The solver's parameters (solver/splocs_params.h): every invalid value is refused with the
// parameter's name, and which schedule the component step runs.
#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/solver/splocs_params.h"

using namespace sdg;

TEST_CASE("the defaults are valid, and every invalid parameter is refused with its name", "[splocs][parameters]") {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    SplocsParams defaults;
    defaults.components = 5;
    CHECK_NOTHROW(validate(defaults, 5));
    auto refusal = [&](auto change, int elements = 100) {
        SplocsParams p = defaults;
        change(p);
        try {
            validate(p, elements);
        } catch (const ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(refusal([](SplocsParams&) {}, 4), Catch::Contains("K = 5 is larger than the number of mesh elements (4)"));
    CHECK_THAT(refusal([](SplocsParams& p) { p.components = 0; }), Catch::Contains("K (number of components) must be at least 1"));
    CHECK_THAT(refusal([](SplocsParams& p) { p.dMin = -0.1; }), Catch::Contains("d_min"));
    CHECK_THAT(refusal([&](SplocsParams& p) { p.dMin = nan; }), Catch::Contains("d_min"));
    CHECK_THAT(refusal([](SplocsParams& p) { p.dMin = 0.5, p.dMax = 0.5; }), Catch::Contains("d_max must be finite and larger than d_min"));
    CHECK_THAT(refusal([&](SplocsParams& p) { p.dMax = inf; }), Catch::Contains("d_max"));
    CHECK_THAT(refusal([](SplocsParams& p) { p.lambda = -1; }), Catch::Contains("lambda must be a finite number >= 0"));
    CHECK_THAT(refusal([&](SplocsParams& p) { p.lambda = inf; }), Catch::Contains("lambda"));
    CHECK_THAT(refusal([](SplocsParams& p) { p.rho = 0; }), Catch::Contains("rho must be a finite number > 0"));
    CHECK_THAT(refusal([&](SplocsParams& p) { p.rho = nan; }), Catch::Contains("rho"));
    CHECK_THAT(refusal([](SplocsParams& p) { p.iterations = 0; }), Catch::Contains("iterations must be at least 1"));
    CHECK_THAT(refusal([](SplocsParams& p) { p.admmIterations = 0; }), Catch::Contains("ADMM iterations must be at least 1"));
    CHECK_THAT(refusal([](SplocsParams& p) { p.tolerance = -1e-3; }), Catch::Contains("tolerance"));
    CHECK_THAT(refusal([](SplocsParams& p) { p.compat = true, p.componentSolver = ComponentSolver::Fast; }),
               Catch::Contains("compat mode runs the reference's exact schedule"));
    // Edge values that are allowed.
    CHECK(refusal([](SplocsParams& p) { p.dMin = 0, p.lambda = 0, p.tolerance = 0; }) == "no error");
    CHECK(refusal([](SplocsParams& p) { p.compat = true, p.componentSolver = ComponentSolver::Admm; }) == "no error");
}

TEST_CASE("the reference schedule runs for Admm, and for Automatic in compat mode only", "[splocs][parameters]") {
    SplocsParams p;
    p.componentSolver = ComponentSolver::Admm;
    CHECK(usesReferenceSchedule(p));
    p.componentSolver = ComponentSolver::Fast;
    CHECK_FALSE(usesReferenceSchedule(p));
    p.componentSolver = ComponentSolver::Automatic;
    CHECK_FALSE(usesReferenceSchedule(p));
    p.compat = true;
    CHECK(usesReferenceSchedule(p));
}
