#include "sparsedg/geometry/rotation_lifting.h"

#include "sparsedg/geometry/element_adjacency.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace sdg {

namespace {

constexpr int kBranches = 2;  // k in [-2, 2]: up to two extra turns either way
constexpr int kMaxSweeps = 50;

}  // namespace

double maxRotationAngle(const Eigen::MatrixXd& X) {
    double m = 0;
    for (Eigen::Index f = 0; f < X.rows(); ++f)
        for (Eigen::Index i = 0; i + 9 <= X.cols(); i += 9) m = std::max(m, X.row(f).segment<3>(i).norm());
    return m;
}

RotationLifting::RotationLifting(const Triangles& faces) : neighbours_(triangleAdjacency(faces)) {}

int RotationLifting::liftFrame(Eigen::RowVectorXd& q, const Eigen::RowVectorXd* previous) const {
    const int n = static_cast<int>(neighbours_.size());
    std::vector<Eigen::Vector3d> axis(n), lifted(n);
    std::vector<double> angle(n);
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d u = q.segment<3>(9 * i).transpose();
        angle[i] = u.norm();
        axis[i] = angle[i] > 1e-12 ? Eigen::Vector3d(u / angle[i]) : Eigen::Vector3d::Zero();
        lifted[i] = u;
    }
    auto candidate = [&](int i, int k) -> Eigen::Vector3d { return (angle[i] + 2.0 * M_PI * k) * axis[i]; };
    std::vector<char> done(n, 0);
    // The branch of triangle i that best agrees with its lifted neighbours and its past.
    auto best = [&](int i) {
        Eigen::Vector3d choice = lifted[i];
        double bestCost = std::numeric_limits<double>::infinity();
        // k = 0, -1, 1, -2, 2: on a tie (no information) the branch nearest the principal one wins.
        for (int step = 0; step <= 2 * kBranches; ++step) {
            const int k = (step % 2 ? -1 : 1) * ((step + 1) / 2);
            if (axis[i].isZero() && k != 0) continue;  // no rotation: no branches
            const Eigen::Vector3d c = candidate(i, k);
            double cost = previous ? (c - previous->segment<3>(9 * i).transpose()).squaredNorm() : 0.0;
            for (int j : neighbours_[i])
                if (done[j]) cost += (c - lifted[j]).squaredNorm();
            if (cost < bestCost - 1e-12) bestCost = cost, choice = c;
        }
        return choice;
    };

    // Breadth-first propagation, one seed per connected piece: its least rotated triangle.
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return angle[a] < angle[b]; });
    for (int seed : order) {
        if (done[seed]) continue;
        lifted[seed] = best(seed);  // with no lifted neighbour: nearest to its past, else principal
        done[seed] = 1;
        std::queue<int> queue;
        queue.push(seed);
        while (!queue.empty()) {
            const int t = queue.front();
            queue.pop();
            for (int j : neighbours_[t]) {
                if (done[j]) continue;
                lifted[j] = best(j);
                done[j] = 1;
                queue.push(j);
            }
        }
    }
    // Local sweeps: move a triangle to another branch whenever that lowers its disagreement.
    for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
        int changed = 0;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d c = best(i);
            if ((c - lifted[i]).squaredNorm() > 1e-18) lifted[i] = c, ++changed;
        }
        if (changed == 0) break;
    }
    int moved = 0;
    for (int i = 0; i < n; ++i) {
        if ((lifted[i] - q.segment<3>(9 * i).transpose()).squaredNorm() > 1e-18) ++moved;
        q.segment<3>(9 * i) = lifted[i].transpose();
    }
    return moved;
}

int RotationLifting::liftSequence(Eigen::MatrixXd& X) const { return liftSequence(X, {0}); }

int RotationLifting::liftSequence(Eigen::MatrixXd& X, const std::vector<int>& sequenceStarts) const {
    int moved = 0;
    Eigen::RowVectorXd previous;
    for (Eigen::Index f = 0; f < X.rows(); ++f) {
        Eigen::RowVectorXd row = X.row(f);
        const bool starts = f == 0 || std::find(sequenceStarts.begin(), sequenceStarts.end(), f) != sequenceStarts.end();
        moved += liftFrame(row, starts ? nullptr : &previous);
        X.row(f) = row;
        previous = std::move(row);
    }
    return moved;
}

}  // namespace sdg
