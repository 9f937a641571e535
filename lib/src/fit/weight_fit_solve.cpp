// The weight fit's solve: damped Gauss-Newton (Levenberg-Marquardt) with box bounds, rank-one
// updates for drags, and the stillness relaxed until the handles are reached (fit/weight_fit.h).
#include "weight_fit_impl.h"

#include "sparsedg/solver/box_quadratic.h"

namespace sdg {

// With a reach: the stillness is relaxed in steps (a quarter each, from where the last step
// ended; the penalty still measured from `start`) until every target is within the reach,
// or the stillness is negligible. The stillest pose that puts the handles where asked.
WeightFitResult WeightFit::Impl::solve(const Eigen::VectorXd& initial, const WeightFitOptions& o) const {
    if (o.anchor.size() && o.anchor.size() != K)
        throw ParameterError("the anchor needs " + std::to_string(K) + " weights, got " + std::to_string(o.anchor.size()));
    const Eigen::VectorXd& start = o.anchor.size() ? o.anchor : initial;
    WeightFitOptions first = o;
    if (!(o.stillness > 0) || o.maxIterations == 0) first.reach = 0;  // nothing to relax
    WeightFitResult result = solveFrom(start, initial, first);
    result.stillness = o.stillness;
    if (!(first.reach > 0)) return result;
    WeightFitOptions relaxed = o;
    const double startObjective = result.startObjective;
    for (int stage = 0; stage < o.reachStages && result.worstTargetDistance > o.reach; ++stage) {
        relaxed.stillness *= 0.25;
        SolveCache kept = takeCache();
        // A drag update's stage (one rank-one iteration) is a try: no exact Jacobian for it.
        const WeightFitResult next = solveFrom(start, result.weights, relaxed, o.rankOneUpdates && o.maxIterations == 1);
        result.iterations += next.iterations;
        result.rejectedSteps += next.rejectedSteps;
        // A handle that relaxing does not bring closer (by a tenth) is out of the components'
        // reach: the stiffer pose stays, rather than deforming the mesh for nothing.
        if (!(next.worstTargetDistance < 0.9 * result.worstTargetDistance)) {
            restoreCache(std::move(kept));
            break;
        }
        result.weights = next.weights;
        result.objective = next.objective;
        result.worstTargetDistance = next.worstTargetDistance;
        result.stillness = relaxed.stillness;
    }
    result.startObjective = startObjective;
    return result;
}

WeightFitResult WeightFit::Impl::solveFrom(const Eigen::VectorXd& start, const Eigen::VectorXd& initial,
                                           const WeightFitOptions& o, bool relaxationStage) const {
    if (initial.size() != K) throw ParameterError("expected " + std::to_string(K) + " weights, got " + std::to_string(initial.size()));
    if (start.size() != K) throw ParameterError("expected " + std::to_string(K) + " weights, got " + std::to_string(start.size()));
    if ((o.lower.size() && o.lower.size() != K) || (o.upper.size() && o.upper.size() != K))
        throw ParameterError("the bounds need " + std::to_string(K) + " entries");
    if (!(o.mu >= 0)) throw ParameterError("the regulariser strength must be >= 0");
    if (!(o.stillness >= 0) || !std::isfinite(o.stillness)) throw ParameterError("the stillness weight must be finite and >= 0");
    const Eigen::MatrixXd* still = o.stillness > 0 ? &stillnessMetric() : nullptr;
    const double inf = std::numeric_limits<double>::infinity();
    const Eigen::VectorXd lower = o.lower.size() ? o.lower : Eigen::VectorXd::Constant(K, -inf);
    const Eigen::VectorXd upper = o.upper.size() ? o.upper : Eigen::VectorXd::Constant(K, inf);
    if ((lower.array() > upper.array()).any()) throw ParameterError("a lower bound is above its upper bound");

    // Dead components (all zero) and components whose bounds coincide keep their weight.
    std::vector<int> free;
    for (int k = 0; k < K; ++k)
        if (alive[k] && lower(k) < upper(k)) free.push_back(k);
    const int m = static_cast<int>(free.size());

    if (!(o.reach >= 0)) throw ParameterError("the reach must be >= 0");
    WeightFitResult result;
    Eigen::VectorXd w = initial.cwiseMax(lower).cwiseMin(upper);
    const bool forward = reconstructor && !adjoint;
    // The linearisation at w: target positions and Jacobian before the placement (raw), and
    // the weighted, placed residuals r and Jacobian jac the step is computed from.
    Positions x;
    Eigen::MatrixXd raw, jac;
    Eigen::VectorXd r;
    bool exact = true;  // raw is the exact Jacobian (not a rank-one update of an older one)
    Matrix3dList gradients, trialGradients;
    auto place = [&](const Eigen::VectorXd& at) {
        jac = raw;
        return residuals(x, &jac, r) + penalty(at, start, o);
    };
    auto linearise = [&](const Eigen::VectorXd& at) {
        x = evaluate(at, &raw, &gradients);
        exact = true;
        if (adjoint) remember(at, x, raw, true);
        ++result.iterations;
        return place(at);
    };
    // A drag: the last solve ended at w with these vertices; only the targets moved.
    double lambda = 0;  // Gauss-Newton first: exact for the linear vertex case; a drag goes on with its damping
    double e = recall(w, x, raw, exact, lambda) ? place(w) : linearise(w);
    result.startObjective = e;
    double nu = 2;
    Eigen::VectorXd trialR;
    bool converged = false;
    bool corrected = false;  // a failed rank-one step has had its secant correction
    // Broyden: the Jacobian that maps the step from w to `to` onto the positions' change there.
    auto secant = [&](const Eigen::VectorXd& to, const Positions& xTo) {
        const Eigen::VectorXd delta = to - w;
        const Positions moved = xTo - x;  // row-major: rows 3 t + axis of raw
        const Eigen::Map<const Eigen::VectorXd> change(moved.data(), moved.size());
        raw.noalias() += (change - raw * delta) * (delta.transpose() / delta.squaredNorm());
    };
    for (int iteration = 0; iteration < o.maxIterations && m > 0 && e > 0 && !converged; ++iteration) {
        Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, m);
        Eigen::VectorXd g(m), lo(m), hi(m);
        Eigen::MatrixXd jf;
        if (m < K) {
            jf.resize(jac.rows(), m);
            for (int a = 0; a < m; ++a) jf.col(a) = jac.col(free[a]);
        }
        const Eigen::MatrixXd& j = m < K ? jf : jac;  // no copy of a whole frame's Jacobian when all are free
        h.selfadjointView<Eigen::Lower>().rankUpdate(j.transpose());
        h.triangularView<Eigen::StrictlyUpper>() = h.transpose();
        g.noalias() = j.transpose() * r;
        if (still) {
            const Eigen::VectorXd pull = *still * (w - start);
            for (int a = 0; a < m; ++a) {
                g(a) += o.stillness * pull(free[a]);
                for (int b = 0; b < m; ++b) h(a, b) += o.stillness * (*still)(free[a], free[b]);
            }
        }
        for (int a = 0; a < m; ++a) {
            h(a, a) += o.mu;
            g(a) += o.mu * (w(free[a]) - start(free[a]));
            lo(a) = lower(free[a]) - w(free[a]);
            hi(a) = upper(free[a]) - w(free[a]);
        }
        const double scale = std::max(h.diagonal().maxCoeff(), 1e-300);
        bool accepted = false, relinearised = false;  // relinearised: a new Jacobian at w, the step again
        for (int attempt = 0; attempt < 40 && !accepted && !relinearised; ++attempt) {
            Eigen::MatrixXd damped = h;
            // A tiny ridge keeps under-determined fits (few handles, mu = 0) solvable: the
            // step then changes the weights least.
            damped.diagonal().array() += lambda + 1e-12 * scale;
            const Eigen::VectorXd step = boxQuadratic(damped, g, lo, hi);
            const double predicted = -(2.0 * g.dot(step) + step.dot(h * step));
            if (!(predicted > 1e-15 * e)) break;  // nothing left to gain
            Eigen::VectorXd trial = w;
            for (int a = 0; a < m; ++a) trial(free[a]) += step(a);
            trial = trial.cwiseMax(lower).cwiseMin(upper);
            // The trial's positions only; the Jacobian follows when the step is taken.
            const Positions trialX = evaluate(trial, nullptr, &trialGradients);
            const double trialE = residuals(trialX, nullptr, trialR) + penalty(trial, start, o);
            if (trialE < e) {
                const double rho = (e - trialE) / predicted;
                const double relative = (e - trialE) / e;
                std::swap(gradients, trialGradients);
                if (o.rankOneUpdates && !forward) {
                    secant(trial, trialX);
                    x = trialX;
                    exact = false;
                    // A step its model predicted badly (less than a quarter of the decrease)
                    // leaves the next solve the exact Jacobian: the rank-one one has drifted.
                    if (adjoint) remember(trial, x, raw, false, rho >= 0.25);
                    e = place(trial);
                } else {
                    x = trialX;
                    e = linearise(trial);
                }
                w = trial;
                lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
                nu = 2;
                accepted = true;
                converged = relative < o.tolerance;
            } else if (!exact && !corrected) {
                // A stale rank-one Jacobian may be what failed. The trial measured the
                // positions at the step's end: the secant update with them makes the
                // Jacobian right along the failed step, and the step is formed again at w
                // (one decode where the exact Jacobian costs several: docs/performance.md).
                secant(trial, trialX);
                if (adjoint) remember(w, x, raw, false);
                e = place(w);
                corrected = true;
                relinearised = true;
            } else if (!exact && relaxationStage) {
                break;  // the corrected Jacobian failed too: the stage ends at w
            } else if (!exact) {
                // The corrected Jacobian failed too: the exact one at w, and try again.
                e = linearise(w);
                relinearised = true;
            } else {
                ++result.rejectedSteps;
                lambda = lambda == 0 ? 1e-6 * scale : lambda * nu;
                nu *= 2;
            }
        }
        if (!accepted && !relinearised) break;
        // The new Jacobian's step belongs to this iteration (a drag update has one; a
        // Jacobian formed and not used would only be carried to the next update). Bounded:
        // a correction happens once, an exact Jacobian only after an accepted rank-one step.
        if (relinearised && !accepted && corrected) --iteration;
    }
    if (adjoint) {
        std::lock_guard<std::mutex> lock(cacheMutex);
        linearDamping = lambda;
    }
    result.weights = w;
    result.objective = e;
    // x holds the positions at w (the last evaluation was of w), as placed for Reference.
    if (o.reach > 0)
        result.worstTargetDistance = targetCount() && x.rows() == targetCount() && placement == FitPlacement::Reference
                                         ? (x - targets).rowwise().norm().maxCoeff()
                                         : worstTargetDistance(w);
    if (reconstructor && !gradients.empty()) {
        std::lock_guard<std::mutex> lock(cacheMutex);
        cachedWeights = w;
        cachedGradients = std::move(gradients);
    }
    return result;
}

}  // namespace sdg
