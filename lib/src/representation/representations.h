#pragma once
// The representations the registry (representation_registry.cpp) knows, one file each.
#include "sparsedg/representation/representation.h"

namespace sdg {

const Representation& deformationGradientRepresentation();  // deformation_gradient_representation.cpp
const Representation& vertexDisplacementRepresentation();   // vertex_displacement_representation.cpp

}  // namespace sdg
