// The box-bounded quadratic programme of the weight fit (solver/box_quadratic.h): the unbounded
// case is the plain solve, and a bounded solution satisfies the optimality (KKT) conditions.
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <limits>
#include <random>

#include "sparsedg/solver/box_quadratic.h"

using namespace sdg;

TEST_CASE("box quadratic: unbounded is the plain solve, one variable is clamped to its bound", "[box-quadratic]") {
    const double inf = std::numeric_limits<double>::infinity();
    Eigen::MatrixXd a(2, 2);
    a << 4, 1, 1, 3;
    const Eigen::Vector2d b(-1, -2);
    const Eigen::VectorXd free = boxQuadratic(a, b, Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(inf, inf));
    CHECK((free - a.ldlt().solve(-b)).norm() < 1e-14);
    // min x^2 - 4x (a = 2, b = -4): x = 2 unbounded, 1 with hi = 1, 0 with hi = 0.
    const Eigen::MatrixXd one = Eigen::MatrixXd::Constant(1, 1, 2.0);
    const Eigen::VectorXd lin = Eigen::VectorXd::Constant(1, -4.0);
    CHECK(boxQuadratic(one, lin, Eigen::VectorXd::Constant(1, -inf), Eigen::VectorXd::Constant(1, 1.0))(0) == 1.0);
    CHECK(boxQuadratic(one, lin, Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 0.0))(0) == 0.0);
    CHECK(boxQuadratic(one, lin, Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 5.0))(0) == Approx(2.0));
}

TEST_CASE("box quadratic: random bounded problems meet the KKT conditions", "[box-quadratic]") {
    std::mt19937 random(5);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < 50; ++trial) {
        const int n = 6;
        Eigen::MatrixXd m(n, n);
        for (int i = 0; i < m.size(); ++i) m.data()[i] = normal(random);
        const Eigen::MatrixXd a = m * m.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
        Eigen::VectorXd b(n), lo(n), hi(n);
        for (int i = 0; i < n; ++i) {
            b(i) = 3 * normal(random);
            lo(i) = -std::abs(normal(random));
            hi(i) = std::abs(normal(random));
        }
        const Eigen::VectorXd x = boxQuadratic(a, b, lo, hi);
        const Eigen::VectorXd g = a * x + b;
        for (int i = 0; i < n; ++i) {
            INFO("trial " << trial << ", variable " << i);
            CHECK(x(i) >= lo(i) - 1e-12);
            CHECK(x(i) <= hi(i) + 1e-12);
            // Free: zero gradient; at the lower bound the gradient pushes down, at the upper up.
            if (x(i) > lo(i) + 1e-9 && x(i) < hi(i) - 1e-9) CHECK(std::abs(g(i)) < 1e-8);
            else if (x(i) <= lo(i) + 1e-9) CHECK(g(i) >= -1e-8);
            else CHECK(g(i) <= 1e-8);
        }
    }
}
