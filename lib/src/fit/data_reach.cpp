// A drag's reach from the components that move the grabbed vertex (see the header).
#include "sparsedg/fit/data_reach.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/geometry/heat_geodesics.h"
#include "sparsedg/pose/component_motion.h"
#include "sparsedg/pose/pose_model.h"

namespace sdg {

struct DataReach::Impl {
    Eigen::MatrixXd displacement;  // V x K, input units
    Eigen::VectorXd peak;          // per component
    double share = 0.1, diagonal = 0;
    HeatGeodesics geodesics;

    Impl(const PoseModel& model, double s)
        : share(s),
          geodesics(model.decomposition().normalization.toInput(model.decomposition().reference), model.decomposition().faces) {
        if (!(share > 0 && share <= 1)) throw ParameterError("the reach's share must be in (0, 1]");
        const Decomposition& d = model.decomposition();
        const int K = d.componentCount();
        displacement.resize(d.reference.rows(), K);
        for (int k = 0; k < K; ++k) displacement.col(k) = componentDisplacement(model, k);
        peak = K ? Eigen::VectorXd(displacement.colwise().maxCoeff().transpose()) : Eigen::VectorXd();
        diagonal = restDiagonal(model);
    }

    void check(int vertex) const {
        if (vertex < 0 || vertex >= displacement.rows())
            throw ParameterError("vertex " + std::to_string(vertex) + " is out of range (0.." + std::to_string(displacement.rows() - 1) + ")");
    }

    std::vector<int> components(int vertex) const {
        check(vertex);
        std::vector<int> out;
        for (int k = 0; k < displacement.cols(); ++k)
            if (peak(k) > 0 && displacement(vertex, k) >= share * peak(k)) out.push_back(k);
        return out;
    }
};

DataReach::DataReach(const PoseModel& model, double share) : impl_(std::make_unique<Impl>(model, share)) {}
DataReach::~DataReach() = default;
DataReach::DataReach(DataReach&&) noexcept = default;
DataReach& DataReach::operator=(DataReach&&) noexcept = default;

std::vector<int> DataReach::components(int vertex) const { return impl_->components(vertex); }

double DataReach::radius(int vertex) const {
    const Impl& m = *impl_;
    const std::vector<int> moving = m.components(vertex);
    if (moving.empty() || !(m.diagonal > 0)) return std::numeric_limits<double>::quiet_NaN();
    const Eigen::VectorXd& distance = m.geodesics.distancesFrom(vertex);
    double reach = 0;
    for (Eigen::Index u = 0; u < m.displacement.rows(); ++u) {
        if (!std::isfinite(distance(u))) continue;
        for (int k : moving)
            if (m.displacement(u, k) >= m.share * m.peak(k)) {
                reach = std::max(reach, distance(u));
                break;
            }
    }
    return reach / m.diagonal;
}

}  // namespace sdg
