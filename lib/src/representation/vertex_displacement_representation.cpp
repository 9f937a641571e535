// Neumann et al. 2013: per-vertex displacements from the reference.
#include <Eigen/Core>

#include "representations.h"
#include "sparsedg/geometry/heat_geodesics.h"

namespace sdg {
namespace {

class VertexSupport : public SupportGeometry {
public:
    VertexSupport(const Positions& reference, const Triangles& faces, const HeatGeodesicsOptions& options)
        : geodesics_(reference, faces, options) {}
    const Eigen::VectorXd& distancesFrom(int element) const override { return geodesics_.distancesFrom(element); }

private:
    HeatGeodesics geodesics_;
};

class VertexDisplacementRepresentation : public Representation {
public:
    Method method() const override { return Method::Vertex; }
    int blockSize() const override { return 3; }
    bool elementsAreTriangles() const override { return false; }
    bool posesAreDisplacements() const override { return true; }
    bool hasRotations() const override { return false; }
    bool localUnderRotation() const override { return false; }

    std::unique_ptr<SupportGeometry> supportGeometry(const Positions& reference, const Triangles& faces,
                                                     const HeatGeodesicsOptions& options) const override {
        return std::make_unique<VertexSupport>(reference, faces, options);
    }
    ElementAdjacency adjacency(const Triangles& faces, int vertexCount) const override {
        return vertexAdjacency(faces, vertexCount);
    }

    Eigen::MatrixXd features(const std::vector<Positions>& frames, const Positions& reference, const Triangles&,
                             StretchRepresentation, const ProgressCallback& progress) const override {
        const int F = static_cast<int>(frames.size());
        Eigen::MatrixXd X(F, 3 * reference.rows());
        for (int f = 0; f < F; ++f) {
            reportProgress(progress, {"features", f + 1, F, 0.0, {}});
            const Positions displacement = frames[static_cast<size_t>(f)] - reference;
            X.row(f) = Eigen::Map<const Eigen::RowVectorXd>(displacement.data(), displacement.size());
        }
        return X;
    }
};

}  // namespace

const Representation& vertexDisplacementRepresentation() {
    static const VertexDisplacementRepresentation representation;
    return representation;
}

}  // namespace sdg
