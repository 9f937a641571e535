// A planted articulated creature (tests/creature.h): body, four legs, neck and tail, 11 joints.
// Decomposed with K = 11 by both methods; prints, per component, the part it moves, the worst
// displacement outside that part and the dead components, and asserts the goal of issue 14:
// every deformation-gradient component moves one part, every vertex outside it by less than 1% of
// the diagonal, no dead component.
//
// The creature as OBJ frames, for `sparsedg evaluate`:
//   SPARSEDG_CREATURE_DIR=/tmp/creature test_planted_creature "[write]"
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "../creature.h"
#include "../support.h"
#include "sparsedg/evaluation/locality.h"
#include "sparsedg/evaluation/metrics.h"
#include "sparsedg/geometry/mesh_validation.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/pose/pose_model.h"
#include "sparsedg/fit/weight_fit.h"

using namespace sdg;

namespace {

double diagonal(const Positions& x) { return (x.colwise().maxCoeff() - x.colwise().minCoeff()).norm(); }

// E_rms of the training frames, measured as `sparsedg evaluate --train-every 1` measures them.
double trainingErms(const MeshSequence& sequence, const Decomposition& d, const PoseModel& model) {
    const PreparedSequence all = prepareSequence(sequence, d.settings);
    std::vector<Positions> originals, reconstructed;
    for (int f = 0; f < d.frameCount(); ++f) {
        const Positions& frame = all.frames[static_cast<size_t>(f)];
        originals.push_back(all.toInputPlacement(f, frame));
        reconstructed.push_back(all.toInputPlacement(f, model.poseNormalised(d.solution.weights.row(f).transpose(), &frame)));
    }
    return ermsError(originals, reconstructed);
}

struct ComponentLeak {
    int part = 0;            // the part with the largest displacement
    double peak = 0;         // its largest displacement, share of the diagonal
    double outside = 0;      // largest displacement of a vertex outside that part, share of the diagonal
    // The same after removing the mean displacement outside the part: what is left when the
    // reference placement's centroid shift (deformation gradients) is not counted.
    double outsideShape = 0;
};

struct MethodReport {
    std::vector<ComponentLeak> components;
    LocalityMeasures locality;
    double erms = 0;
    int leaking = 0;  // live components that move some vertex outside their part by >= 1%
};

MethodReport report(const test::Creature& creature, const Decomposition& d, const char* label) {
    const PoseModel model(d);
    MethodReport r;
    r.locality = measureLocality(model);
    r.erms = trainingErms(creature.sequence, d, model);
    const double diag = restDiagonal(model);
    std::printf("\n%s, K = %d: training E_rms %.4f, support %.1f%%, support_1pct %.1f%%, moving share %.1f%%, dead %d\n", label,
                d.componentCount(), r.erms, 100 * r.locality.meanSupport, 100 * r.locality.meanSupport1pct,
                100 * r.locality.meanMovingShare, r.locality.deadCount);
    std::printf("  %3s %-16s %10s %12s %14s %8s %8s\n", "k", "moves part", "peak/diag", "outside/diag",
                "-translation", "moving", "sup_1pct");
    const Positions rest = model.pose(Eigen::VectorXd::Zero(d.componentCount()));
    for (int k = 0; k < d.componentCount(); ++k) {
        const Eigen::VectorXd moved = componentDisplacement(model, k);
        const Positions motion = model.pose(Eigen::VectorXd::Unit(d.componentCount(), k)) - rest;
        std::vector<double> peakPerPart(static_cast<size_t>(creature.partCount()), 0.0);
        for (Eigen::Index v = 0; v < moved.size(); ++v) {
            double& peak = peakPerPart[static_cast<size_t>(creature.part[static_cast<size_t>(v)])];
            peak = std::max(peak, moved(v));
        }
        ComponentLeak c;
        c.part = static_cast<int>(std::max_element(peakPerPart.begin(), peakPerPart.end()) - peakPerPart.begin());
        c.peak = peakPerPart[static_cast<size_t>(c.part)] / diag;
        Eigen::RowVector3d outsideMean = Eigen::RowVector3d::Zero();
        int outsideCount = 0;
        for (Eigen::Index v = 0; v < moved.size(); ++v)
            if (creature.part[static_cast<size_t>(v)] != c.part) {
                c.outside = std::max(c.outside, moved(v) / diag);
                outsideMean += motion.row(v);
                ++outsideCount;
            }
        outsideMean /= std::max(1, outsideCount);
        for (Eigen::Index v = 0; v < moved.size(); ++v)
            if (creature.part[static_cast<size_t>(v)] != c.part)
                c.outsideShape = std::max(c.outsideShape, (motion.row(v) - outsideMean).norm() / diag);
        const bool dead = r.locality.dead[static_cast<size_t>(k)];
        if (!dead && c.outside >= kLocalityFraction) ++r.leaking;
        std::printf("  %3d %-16s %10.4f %12.4f %14.4f %7.1f%% %7.1f%% %s\n", k,
                    creature.partNames[static_cast<size_t>(c.part)].c_str(), c.peak, c.outside, c.outsideShape,
                    100 * r.locality.movingShare[static_cast<size_t>(k)],
                    100 * r.locality.support1pct[static_cast<size_t>(k)],
                    dead ? "dead" : c.outside >= kLocalityFraction ? "leaks" : "");
        r.components.push_back(c);
    }
    std::printf("  leaking (live, some vertex outside its part moved by >= 1%% of the diagonal): %d of %d\n", r.leaking,
                d.componentCount() - r.locality.deadCount);
    std::fflush(stdout);
    return r;
}

}  // namespace

TEST_CASE("the planted creature is one closed manifold whose parts move as planted", "[creature]") {
    const test::Creature creature = test::makeCreature(80);
    const MeshSequence& s = creature.sequence;
    INFO(s.vertexCount() << " vertices, " << s.triangleCount() << " triangles");
    CHECK(s.vertexCount() > 3000);
    CHECK(s.vertexCount() < 6000);
    CHECK(s.frameCount() == 80);
    CHECK(creature.jointCount == 11);
    REQUIRE(creature.partCount() == 7);
    REQUIRE(creature.part.size() == static_cast<size_t>(s.vertexCount()));

    // Valid for the library, one connected piece without boundary, in the rest and the last pose.
    REQUIRE_NOTHROW(validateReferenceMesh(s.referenceMesh(), "creature"));
    REQUIRE_NOTHROW(validateReferenceMesh({s.frames.back(), s.faces}, "creature, last frame"));
    int pieces = 0;
    vertexComponents(s.faces, s.vertexCount(), &pieces);
    CHECK(pieces == 1);
    CHECK(boundaryEdgeCount(s.faces) == 0);

    // The body only translates; every limb moves by well over 1% of the diagonal in some frame.
    const double diag = diagonal(s.frames[0]);
    std::vector<double> largest(static_cast<size_t>(creature.partCount()), 0.0);
    double bodyDeformation = 0;
    for (const Positions& x : s.frames) {
        const Positions motion = x - s.frames[0];
        Eigen::RowVector3d bodyShift = Eigen::RowVector3d::Zero();
        for (int v = 0; v < s.vertexCount(); ++v)
            if (creature.part[static_cast<size_t>(v)] == 0) {
                bodyShift = motion.row(v);
                break;
            }
        for (int v = 0; v < s.vertexCount(); ++v) {
            const int p = creature.part[static_cast<size_t>(v)];
            const double relative = (motion.row(v) - bodyShift).norm();
            if (p == 0) bodyDeformation = std::max(bodyDeformation, relative);
            largest[static_cast<size_t>(p)] = std::max(largest[static_cast<size_t>(p)], relative / diag);
        }
    }
    CHECK(bodyDeformation < 1e-12 * diag);

    // What the rigid alignment onto frame 0 (--align, and global motion for deformation gradients)
    // does to the body: the limbs' motion tilts the least-squares fit, so the aligned body moves.
    DecompositionSettings align;
    align.method = Method::Vertex;
    align.align = true;
    const PreparedSequence aligned = prepareSequence(s, align);
    double alignedBody = 0;
    for (const Positions& x : aligned.frames)
        for (int v = 0; v < s.vertexCount(); ++v)
            if (creature.part[static_cast<size_t>(v)] == 0)
                alignedBody = std::max(alignedBody, (x.row(v) - aligned.frames[0].row(v)).norm());
    std::printf("rigid alignment onto frame 0 moves the body by up to %.2f%% of the diagonal\n",
                100 * alignedBody / diagonal(aligned.frames[0]));
    for (int p = 1; p < creature.partCount(); ++p) {
        INFO(creature.partNames[static_cast<size_t>(p)] << " moves by " << largest[static_cast<size_t>(p)] << " of the diagonal");
        CHECK(largest[static_cast<size_t>(p)] > 0.05);
    }
}

TEST_CASE("planted creature, K = joints: which part each component moves and what leaks", "[creature][slow]") {
    const test::Creature creature = test::makeCreature(80);
    const int K = creature.jointCount;

    DecompositionSettings dg;
    dg.solver.components = K;
    const Decomposition dgResult = decompose(creature.sequence, dg);
    REQUIRE(dgResult.componentCount() == K);
    const MethodReport dgReport = report(creature, dgResult, "deformation gradients (defaults)");

    // The creature only translates as a whole, which deformation gradients do not see; without
    // the rigid alignment that global motion implies, the body does not move in the data.
    DecompositionSettings dgNoMotion = dg;
    dgNoMotion.globalMotion = Toggle::Off;
    const Decomposition dgNoMotionResult = decompose(creature.sequence, dgNoMotion);
    const MethodReport dgNoMotionReport = report(creature, dgNoMotionResult, "deformation gradients (--global-motion off)");

    DecompositionSettings vertex;
    vertex.method = Method::Vertex;
    vertex.align = true;
    vertex.solver.components = K;
    const Decomposition vertexResult = decompose(creature.sequence, vertex);
    const MethodReport vertexReport = report(creature, vertexResult, "vertex SPLOCS (--align)");

    for (const MethodReport* r : {&dgReport, &dgNoMotionReport, &vertexReport}) {
        CHECK(std::isfinite(r->erms));
        CHECK(std::isfinite(r->locality.meanSupport1pct));
        for (const ComponentLeak& c : r->components) {
            CHECK(std::isfinite(c.peak));
            CHECK(std::isfinite(c.outside));
        }
    }
    // What vertex SPLOCS achieves today: no dead component, each moves a limb most, and every
    // limb is some component's. (Its components leak too: the rigid alignment moves the body,
    // see the first test case.)
    CHECK(vertexReport.locality.deadCount == 0);
    std::vector<int> owners(static_cast<size_t>(creature.partCount()), 0);
    for (const ComponentLeak& c : vertexReport.components) ++owners[static_cast<size_t>(c.part)];
    CHECK(owners[0] == 0);
    for (int p = 1; p < creature.partCount(); ++p) {
        INFO(creature.partNames[static_cast<size_t>(p)]);
        CHECK(owners[static_cast<size_t>(p)] > 0);
    }

    // The goal (issue 14): with the edited pose's placement and stiffened undeformed triangles,
    // the dominant part's motion removed, signed weights and connected supports, no deformation-
    // gradient component is dead or moves a vertex outside its part by 1% of the diagonal, and
    // they move fewer vertices than vertex SPLOCS' (measured: 9.1% against 27.3%). Without the
    // stiffening one leg component pulled the body's hip by 1.3% of the diagonal.
    CHECK(dgReport.locality.deadCount == 0);
    CHECK(dgReport.leaking == 0);
    CHECK(dgReport.locality.meanMovingShare < vertexReport.locality.meanMovingShare);
    // Connected supports are what stops most leaks: without them (the same signed weights) more
    // DG components move vertices outside their part.
    DecompositionSettings unconnected = dg;
    unconnected.connectedSupports = Toggle::Off;
    const MethodReport unconnectedReport =
        report(creature, decompose(creature.sequence, unconnected), "deformation gradients (--connected-supports off)");
    CHECK(dgReport.leaking < unconnectedReport.leaking);
}

TEST_CASE("write the creature as OBJ frames to $SPARSEDG_CREATURE_DIR", "[.][write]") {
    const char* folder = std::getenv("SPARSEDG_CREATURE_DIR");
    if (!folder || !*folder) FAIL("set SPARSEDG_CREATURE_DIR to the folder to write");
    const char* frames = std::getenv("SPARSEDG_CREATURE_FRAMES");
    const test::Creature creature = test::makeCreature(frames && *frames ? std::atoi(frames) : 80);
    test::writeCreature(creature, folder);
    std::printf("wrote %d frames of %d vertices and parts.txt to %s\n", creature.sequence.frameCount(),
                creature.sequence.vertexCount(), folder);
}

// Issue 22: a drag of one foot about 5% of the diagonal moves nothing outside its leg by more
// than 0.5% of the diagonal, and the foot reaches its target to 0.5%, for each of the four legs.
// The target is where the foot is, relative to the body, in the frame where that offset is
// nearest 5% of the diagonal: a place the leg's own joints reach.
TEST_CASE("planted creature: dragging a foot moves only its leg", "[creature][slow]") {
    const test::Creature creature = test::makeCreature(80);
    DecompositionSettings dg;
    dg.solver.components = creature.jointCount;
    const Decomposition d = decompose(creature.sequence, dg);
    const PoseModel model(d);
    const int K = d.componentCount();
    const Positions rest = model.pose(Eigen::VectorXd::Zero(K));
    const double diag = diagonal(rest);
    const Positions& frame0 = creature.sequence.frames[0];
    Eigen::RowVector3d bodyCentre = Eigen::RowVector3d::Zero();
    int bodyVertices = 0;
    for (int v = 0; v < rest.rows(); ++v)
        if (creature.part[static_cast<size_t>(v)] == 0) bodyCentre += rest.row(v), ++bodyVertices;
    bodyCentre /= bodyVertices;
    WeightFit fit(model);
    int legs = 0;
    for (int p = 1; p < creature.partCount(); ++p) {
        const std::string& name = creature.partNames[static_cast<size_t>(p)];
        if (name.find("leg") == std::string::npos) continue;
        ++legs;
        int foot = -1;
        for (int v = 0; v < rest.rows(); ++v)
            if (creature.part[static_cast<size_t>(v)] == p &&
                (foot < 0 || (rest.row(v) - bodyCentre).norm() > (rest.row(foot) - bodyCentre).norm()))
                foot = v;
        // The foot's motion relative to the body (the creature also translates).
        Eigen::RowVector3d offset = Eigen::RowVector3d::Zero();
        for (const Positions& x : creature.sequence.frames) {
            Eigen::RowVector3d shift = Eigen::RowVector3d::Zero();
            for (int v = 0; v < rest.rows(); ++v)
                if (creature.part[static_cast<size_t>(v)] == 0) shift += x.row(v) - frame0.row(v);
            const Eigen::RowVector3d m = x.row(foot) - frame0.row(foot) - shift / bodyVertices;
            if (std::abs(m.norm() - 0.05 * diag) < std::abs(offset.norm() - 0.05 * diag)) offset = m;
        }
        REQUIRE(offset.norm() > 0.02 * diag);
        VertexTargets handle;
        handle.vertices = {foot};
        handle.positions = rest.row(foot) + offset;
        fit.setTargets(handle);
        for (double stillness : {0.0, kHandleStillness}) {
            WeightFitOptions options = handleFitOptions();
            options.stillness = stillness;
            const Eigen::VectorXd w = fit.solve(Eigen::VectorXd::Zero(K), options).weights;
            const Positions pose = model.pose(w);
            double outside = 0;
            for (int v = 0; v < rest.rows(); ++v)
                if (creature.part[static_cast<size_t>(v)] != p) outside = std::max(outside, (pose.row(v) - rest.row(v)).norm() / diag);
            const double error = (pose.row(foot) - handle.positions).norm() / diag;
            std::printf("%-16s foot %4d dragged %.2f%%, stillness %.2f: handle error %.3f%%, largest motion outside the leg "
                        "%.3f%% of the diagonal\n",
                        name.c_str(), foot, 100 * offset.norm() / diag, stillness, 100 * error, 100 * outside);
            if (stillness > 0) {
                INFO(name);
                CHECK(error <= 0.005);
                CHECK(outside <= 0.005);
            }
        }
    }
    CHECK(legs == 4);
}
