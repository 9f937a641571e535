#include "sparsedg/geometry/rotation.h"

#include <cmath>

namespace sdg {

Eigen::Vector3d axisAngleToPaper(const Eigen::Vector3d& w) { return {-w.z(), w.y(), -w.x()}; }

Eigen::Vector3d paperToAxisAngle(const Eigen::Vector3d& u) { return {-u(2), u(1), -u(0)}; }

Eigen::Vector3d rotationLog(const Eigen::Matrix3d& r) {
    // s = sin(angle) * axis, the axial vector of the antisymmetric part.
    const Eigen::Vector3d s(0.5 * (r(2, 1) - r(1, 2)), 0.5 * (r(0, 2) - r(2, 0)), 0.5 * (r(1, 0) - r(0, 1)));
    const double sinAngle = s.norm();
    const double cosAngle = 0.5 * (r.trace() - 1.0);
    // atan2 keeps full relative precision at both ends, unlike acos or asin.
    const double angle = std::atan2(sinAngle, cosAngle);

    Eigen::Vector3d w;
    if (angle < 1e-4) {
        // angle / sin(angle) = 1 + angle^2/6 + 7 angle^4/360 + O(angle^6).
        const double a2 = angle * angle;
        w = (1.0 + a2 / 6.0 + 7.0 * a2 * a2 / 360.0) * s;
    } else if (cosAngle > 0.0) {
        w = (angle / sinAngle) * s;
    } else {
        // Past pi/2, s/|s| loses precision as sin -> 0; the symmetric part is
        // (1 - cos) n n^T + cos I, where 1 - cos >= 1, so its largest column gives n to round-off.
        Eigen::Matrix3d b = 0.5 * (r + r.transpose());
        b.diagonal().array() -= cosAngle;
        int column = 0;
        b.diagonal().maxCoeff(&column);
        Eigen::Vector3d axis = b.col(column).normalized();
        // The sign only matters where sin is resolvable; at exactly pi both signs are the same rotation.
        if (axis.dot(s) < 0.0) axis = -axis;
        w = angle * axis;
    }
    return axisAngleToPaper(w);
}

Eigen::Matrix3d rotationExp(const Eigen::Vector3d& u) {
    // Rodrigues with K = [w]x: U = cos t I + (sin t / t) K + ((1 - cos t) / t^2) w w^T, since
    // K^2 = w w^T - t^2 I. One sin/cos pair of t/2 gives all three coefficients without the
    // cancellation in 1 - cos t.
    const Eigen::Vector3d w = paperToAxisAngle(u);
    const double t2 = w.squaredNorm();
    double a, b, c;  // sin(t)/t, (1 - cos t)/t^2, cos t
    if (t2 < 1e-8) {  // t < 1e-4: the series is exact to round-off there
        a = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
        b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
        c = 1.0 - t2 * b;
    } else {
        const double t = std::sqrt(t2);
        const double sh = std::sin(0.5 * t), ch = std::cos(0.5 * t);
        a = 2.0 * sh * ch / t;
        b = 2.0 * sh * sh / t2;
        c = 1.0 - 2.0 * sh * sh;
    }
    Eigen::Matrix3d r = b * (w * w.transpose());
    r.diagonal().array() += c;
    r(0, 1) -= a * w.z();
    r(1, 0) += a * w.z();
    r(0, 2) += a * w.y();
    r(2, 0) -= a * w.y();
    r(1, 2) -= a * w.x();
    r(2, 1) += a * w.x();
    return r;
}

}  // namespace sdg
