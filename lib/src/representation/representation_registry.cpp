// The one place a method is mapped to its representation.
#include "sparsedg/representation/representation.h"

#include "representations.h"

namespace sdg {

const Representation& representationOf(Method method) {
    switch (method) {
        case Method::DeformationGradient: return deformationGradientRepresentation();
        case Method::Vertex: return vertexDisplacementRepresentation();
    }
    return deformationGradientRepresentation();
}

}  // namespace sdg
