// Huang et al. 2014: per-triangle deformation gradients, polar-decomposed, q = [log R; S - I].
#include <Eigen/Core>

#include "representations.h"
#include "sparsedg/geometry/deformation_gradient.h"
#include "sparsedg/geometry/heat_geodesics.h"

namespace sdg {
namespace {

class TriangleSupport : public SupportGeometry {
public:
    TriangleSupport(const Positions& reference, const Triangles& faces, const HeatGeodesicsOptions& options)
        : geodesics_(reference, faces, options) {}
    const Eigen::VectorXd& distancesFrom(int element) const override { return geodesics_.distancesFrom(element); }

private:
    TriangleGeodesics geodesics_;
};

class DeformationGradientRepresentation : public Representation {
public:
    Method method() const override { return Method::DeformationGradient; }
    int blockSize() const override { return 9; }
    bool elementsAreTriangles() const override { return true; }
    bool posesAreDisplacements() const override { return false; }
    bool hasRotations() const override { return true; }
    bool localUnderRotation() const override { return true; }

    std::unique_ptr<SupportGeometry> supportGeometry(const Positions& reference, const Triangles& faces,
                                                     const HeatGeodesicsOptions& options) const override {
        return std::make_unique<TriangleSupport>(reference, faces, options);
    }
    ElementAdjacency adjacency(const Triangles& faces, int) const override { return triangleAdjacency(faces); }

    Eigen::MatrixXd features(const std::vector<Positions>& frames, const Positions& reference, const Triangles& faces,
                             StretchRepresentation stretch, const ProgressCallback& progress) const override {
        const int F = static_cast<int>(frames.size());
        Eigen::MatrixXd X(F, 9 * faces.rows());
        const DeformationGradients gradients(reference, faces);
        for (int f = 0; f < F; ++f) {
            reportProgress(progress, {"features", f + 1, F, 0.0, {}});
            const Features q = gradients.features(frames[static_cast<size_t>(f)], stretch);
            X.row(f) = Eigen::Map<const Eigen::RowVectorXd>(q.data(), q.size());
        }
        return X;
    }
};

}  // namespace

const Representation& deformationGradientRepresentation() {
    static const DeformationGradientRepresentation representation;
    return representation;
}

}  // namespace sdg
