#pragma once
// What a decomposition decomposes: a frame as per-element features, a block of b numbers per
// element (docs/method.md section 1). Deformation gradients (Huang et al. 2014) and vertex
// displacements (Neumann et al. 2013) are the two; what differs between them is asked of this
// interface, never of the method's name, so a third representation is one new file here and an
// entry in representation_registry.cpp.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/geometry/deformation_gradient.h"  // StretchRepresentation
#include "sparsedg/geometry/element_adjacency.h"
#include "sparsedg/geometry/heat_geodesics.h"        // HeatGeodesicsOptions
#include "sparsedg/solver/splocs_solver.h"           // WeightConstraint

namespace sdg {

enum class Method {
    DeformationGradient,  // Huang et al. 2014: per-triangle q = [log U; P - I], block size 9
    Vertex,               // Neumann et al. 2013: vertex displacements, block size 3
};

// Geodesic distances between elements on the reference, for the support maps (section 6):
// factored once, cached per source.
class SupportGeometry {
public:
    virtual ~SupportGeometry() = default;
    virtual const Eigen::VectorXd& distancesFrom(int element) const = 0;
};

class Representation {
public:
    virtual ~Representation() = default;

    virtual Method method() const = 0;
    // Numbers per element.
    virtual int blockSize() const = 0;
    // The elements are the mesh's triangles; otherwise its vertices.
    virtual bool elementsAreTriangles() const = 0;
    int elementCount(const Positions& reference, const Triangles& faces) const {
        return elementsAreTriangles() ? static_cast<int>(faces.rows()) : static_cast<int>(reference.rows());
    }

    // A pose is the reference plus the features (displacements): linear in the weights, no solve,
    // morph targets are exact, and a pose keeps the translation its weights give. Otherwise the
    // features are decoded per element and the positions solved for (docs/method.md section 7),
    // which carries no translation.
    virtual bool posesAreDisplacements() const = 0;
    // The features hold per-element rotations (rotation vectors that may need lifting to be
    // consistent over triangles and time).
    virtual bool hasRotations() const = 0;
    // The features are invariant to a rigid motion of a part of the mesh up to that part's own
    // elements: a limb's rotation is in its triangles only. Such representations remove the
    // frames' rigid motion by default (global motion Auto), may fit it to the dominant rigid part,
    // keep each component's heaviest connected region (connected supports Auto), and take signed
    // weights (WeightConstraint::Automatic). Vertex displacements are not: rotating a limb
    // displaces every vertex of it, and the whole-mesh fit is the one that keeps them small.
    virtual bool localUnderRotation() const = 0;
    // The weight constraint WeightConstraint::Automatic resolves to (compat mode: NonNegative).
    WeightConstraint automaticConstraint() const {
        return localUnderRotation() ? WeightConstraint::Signed : WeightConstraint::NonNegative;
    }

    // The support geometry of the reference's elements.
    virtual std::unique_ptr<SupportGeometry> supportGeometry(const Positions& reference, const Triangles& faces,
                                                             const HeatGeodesicsOptions& options) const = 0;
    // Elements that share a vertex or an edge (connected supports).
    virtual ElementAdjacency adjacency(const Triangles& faces, int vertexCount) const = 0;
    // One row per frame of the data matrix X (b numbers per element), relative to `reference`;
    // progress stage "features", one step per frame.
    virtual Eigen::MatrixXd features(const std::vector<Positions>& frames, const Positions& reference,
                                     const Triangles& faces, StretchRepresentation stretch,
                                     const ProgressCallback& progress = {}) const = 0;
};

// The representation of a method (representation_registry.cpp).
const Representation& representationOf(Method method);

}  // namespace sdg
