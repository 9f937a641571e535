#pragma once
// Pre-processing (docs/method.md section 3): rigid alignment and unit-box normalisation.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "sparsedg/core/mesh.h"

namespace sdg {

// normalised = (input - offset) / scale; input = normalised * scale + offset.
struct Normalization {
    Eigen::RowVector3d offset = Eigen::RowVector3d::Zero();
    double scale = 1.0;
    Positions toNormalised(const Positions& input) const;
    Positions toInput(const Positions& normalised) const;
};

// x_aligned = x * R^T + t (row vectors): the least-squares rigid motion of a frame onto frame 0.
struct RigidMotion {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::RowVector3d translation = Eigen::RowVector3d::Zero();
    Positions apply(const Positions& x) const;
    Positions applyInverse(const Positions& x) const;
};

// Points lie on one line when the second singular value of their spread is at most this share
// of the first: a spin about that line is then not determined (kabsch, handle fits).
constexpr double kOneLineRatio = 1e-6;

// Kabsch with the reflection fix on the smallest singular value. Points on one line (the second
// singular value of their covariance at most kOneLineRatio of the first) fix no spin about it: the
// line is turned the shortest way. One point, or all at one place: the translation alone.
RigidMotion kabsch(const Positions& from, const Positions& to);
// The same with a weight per vertex (weights >= 0, not all 0).
RigidMotion weightedKabsch(const Positions& from, const Positions& to, const Eigen::VectorXd& weights);
// The rigid motion of the part of `from` that moves most rigidly onto `to`: Kabsch, then
// iteratively reweighted (Cauchy weights 1 / (1 + (r / c)^2) of each vertex's residual r, with
// c = the median residual, at least 1e-3 of the diagonal: the scale shrinks as the fit settles on
// the majority of the vertices). On an articulated body this is the motion of its largest rigid
// part (a trunk), where plain Kabsch returns a compromise between the trunk and the limbs that
// puts a rotation into every part.
RigidMotion dominantRigidMotion(const Positions& from, const Positions& to);

// Share of the vertices of `from` that `motion` brings within `tolerance` of their place in `to`.
double rigidShare(const RigidMotion& motion, const Positions& from, const Positions& to, double tolerance);

// Mean over all frames and vertices; scale = longest side of the bounding box of the animation.
Normalization computeNormalization(const std::vector<Positions>& frames);

}  // namespace sdg
