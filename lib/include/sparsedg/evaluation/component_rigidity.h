#pragma once
// How much of what a component moves is a rigid motion of whole parts, and how much is
// deformation (issue 31: three DG components of the captured jump each move more than 80% of the
// vertices). Read with the moving share (evaluation/locality.h): a component alone at weight 1,
// as the studio's edited pose shows it, against the pose at weights 0; a vertex moves when it is
// displaced by more than 1% of the rest diagonal. Printed by `evaluate --rigidity-report`.
#include <vector>

namespace sdg {

class PoseModel;

// A triangle is near-rigid when the stretch of its deformation gradient from the rest pose to the
// component's pose (singular values s, |s - 1|) is below this.
constexpr double kNearRigidStretch = 0.05;
// The core of a component: the fewest elements that carry this share of its squared features.
constexpr double kCoreShare = 0.9;

struct ComponentRigidity {
    // Per component.
    std::vector<double> movingShare, support1pct;  // as measureLocality counts them (locality.h)
    std::vector<double> nearRigidTriangles;  // near-rigid share of the triangles touching a moving vertex
    std::vector<double> partsExplained;      // share of the moving vertices' squared displacement that
                                             // one rigid motion per part explains: parts are the connected
                                             // regions of near-rigid triangles (10 vertices or more); the
                                             // moving vertices in none count as unexplained
    std::vector<double> oneRigidExplained;   // the same with one rigid motion of all moving vertices
    std::vector<double> movingBeyondRigid;   // share of all vertices that still move after that one
                                             // rigid motion is taken out (at most the moving share)
    std::vector<double> coreElements;        // share of elements in the core (kCoreShare)
    std::vector<double> coreMoving;          // the moving share of the component cut to its core
    // Means over the components.
    double meanNearRigidTriangles = 0, meanPartsExplained = 0, meanOneRigidExplained = 0, meanMovingBeyondRigid = 0,
           meanCoreElements = 0, meanCoreMoving = 0;
};

// Poses 2K + 1 meshes (a solve each for deformation gradients) and prefactors one more model
// (the components cut to their cores).
ComponentRigidity measureComponentRigidity(const PoseModel& model);

}  // namespace sdg
