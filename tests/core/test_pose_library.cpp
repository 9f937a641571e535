// The pose library's contract: names unique and non-empty, K finite weights per pose, order kept;
// a refused change leaves the library as it was.
#include <catch2/catch.hpp>

#include <functional>
#include <limits>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/pose_library.h"

using namespace sdg;

namespace {

std::string parameterErrorOf(const std::function<void()>& change) {
    try {
        change();
    } catch (const ParameterError& e) {
        return e.what();
    }
    return "(no ParameterError)";
}

}  // namespace

TEST_CASE("poses keep their order, names and weights, and rename, replace and remove act on one pose", "[poses]") {
    PoseLibrary library(2);
    library.add("open", Eigen::Vector2d(0.25, -1.0));
    library.add("closed", Eigen::Vector2d(1.5, 0.0));
    library.add("half", Eigen::Vector2d(0.5, 0.5));
    REQUIRE(library.size() == 3);
    CHECK(library.at(0).name == "open");
    CHECK(library.at(2).name == "half");
    CHECK(library.find("closed") == 1);
    CHECK(library.find("Closed") == -1);  // names are case-sensitive

    library.rename(1, "shut");
    CHECK(library.find("closed") == -1);
    CHECK(library.at(1).name == "shut");
    CHECK(library.at(1).weights == Eigen::Vector2d(1.5, 0.0));
    library.rename(1, "shut");  // its own name
    library.setWeights(2, Eigen::Vector2d(-0.75, 2.0));
    CHECK(library.at(2).weights == Eigen::Vector2d(-0.75, 2.0));
    library.remove(0);
    REQUIRE(library.size() == 2);
    CHECK(library.at(0).name == "shut");
    CHECK(library.at(1).name == "half");
}

TEST_CASE("invalid names, taken names and bad weights are refused and change nothing", "[poses]") {
    PoseLibrary library(3);
    library.add("a", Eigen::Vector3d(1, 2, 3));
    library.add("b", Eigen::Vector3d(4, 5, 6));
    const PoseLibrary before = library;

    CHECK_THAT(parameterErrorOf([&] { library.add("a", Eigen::Vector3d::Zero()); }), Catch::Contains("\"a\" already exists"));
    CHECK_THAT(parameterErrorOf([&] { library.add("", Eigen::Vector3d::Zero()); }), Catch::Contains("empty"));
    CHECK_THAT(parameterErrorOf([&] { library.add("  \t", Eigen::Vector3d::Zero()); }), Catch::Contains("blank"));
    CHECK_THAT(parameterErrorOf([&] { library.add("two\nlines", Eigen::Vector3d::Zero()); }), Catch::Contains("line break"));
    CHECK_THAT(parameterErrorOf([&] { library.add(std::string("nul\0x", 5), Eigen::Vector3d::Zero()); }),
               Catch::Contains("NUL"));
    CHECK_THAT(parameterErrorOf([&] { library.add("short", Eigen::Vector2d::Zero()); }),
               Catch::Contains("\"short\" has 2 weights, expected K = 3"));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(parameterErrorOf([&] { library.add("nan", Eigen::Vector3d(0, nan, 0)); }), Catch::Contains("weight 1"));
    CHECK_THAT(parameterErrorOf([&] { library.rename(1, "a"); }), Catch::Contains("\"a\" already exists"));
    CHECK_THAT(parameterErrorOf([&] { library.rename(0, ""); }), Catch::Contains("empty"));
    CHECK_THAT(parameterErrorOf([&] { library.setWeights(0, Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity())); }), Catch::Contains("\"a\""));
    CHECK_THAT(parameterErrorOf([&] { library.remove(2); }), Catch::Contains("pose 2 does not exist"));
    CHECK_THAT(parameterErrorOf([&] { library.at(-1); }), Catch::Contains("pose -1 does not exist"));
    CHECK(library == before);
}

TEST_CASE("libraries are equal when names, order and every weight are", "[poses]") {
    PoseLibrary a(1), b(1);
    a.add("p", Eigen::VectorXd::Constant(1, 0.1));
    a.add("q", Eigen::VectorXd::Constant(1, 0.2));
    b.add("q", Eigen::VectorXd::Constant(1, 0.2));
    b.add("p", Eigen::VectorXd::Constant(1, 0.1));
    CHECK(a != b);  // order matters
    b.remove(0);
    b.add("q", Eigen::VectorXd::Constant(1, 0.2));
    CHECK(a == b);
    b.setWeights(1, Eigen::VectorXd::Constant(1, 0.2 + 1e-16));
    CHECK(a != b);
    CHECK(PoseLibrary(1) != PoseLibrary(2));
}
