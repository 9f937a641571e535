#pragma once
// Rotation log and exp in the paper's basis (docs/method.md section 4):
// u = ((log U)_01, (log U)_02, (log U)_12); with the axis-angle vector w, u = (-w_z, w_y, -w_x).
#include <Eigen/Core>

namespace sdg {

// Stable for all angles in [0, pi] (series near 0, axis from the symmetric part near pi).
Eigen::Vector3d rotationLog(const Eigen::Matrix3d& rotation);
// Rodrigues, Taylor series below angle 1e-4.
Eigen::Matrix3d rotationExp(const Eigen::Vector3d& u);

// Axis-angle vector w (|w| = angle) <-> paper-basis vector u.
Eigen::Vector3d axisAngleToPaper(const Eigen::Vector3d& w);
Eigen::Vector3d paperToAxisAngle(const Eigen::Vector3d& u);

}  // namespace sdg
