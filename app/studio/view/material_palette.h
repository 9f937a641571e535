#pragma once
// The colours of an input's material groups: a group's diffuse colour (Kd) where its OBJ .mtl
// gives one, else a colour of a categorical palette (distinct hues, none the mesh's grey).
#include <QColor>
#include <QList>

#include "sparsedg/core/mesh.h"

namespace studio {

struct MaterialColours {
    QList<QColor> colours;  // one per surface.materials entry
    QList<bool> fromKd;     // whether that colour is the .mtl's Kd
};

MaterialColours materialColours(const sdg::Surface& surface);

}  // namespace studio
