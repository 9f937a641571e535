#include "view/colour_tables.h"

#include <vtkLookupTable.h>
#include <vtkVariant.h>

namespace studio {

namespace {

const double kBlue[3] = {0.05, 0.25, 0.85};

}  // namespace

void fillGreyToBlue(vtkLookupTable& table) {
    const int n = 256;
    table.SetNumberOfTableValues(n);
    table.Build();
    for (int i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / (n - 1);
        table.SetTableValue(i, kMeshGrey + t * (kBlue[0] - kMeshGrey), kMeshGrey + t * (kBlue[1] - kMeshGrey),
                            kMeshGrey + t * (kBlue[2] - kMeshGrey), 1.0);
    }
}

void fillLeakRamp(vtkLookupTable& table) {
    const int n = 256;
    const double yellow[3] = {0.98, 0.86, 0.25}, red[3] = {0.86, 0.22, 0.16};
    table.SetNumberOfTableValues(n);
    table.Build();
    for (int i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / (n - 1);
        const double* from = t < 1.0 / 3 ? yellow : red;
        const double* to = t < 1.0 / 3 ? red : kBlue;
        const double u = t < 1.0 / 3 ? 3 * t : (t - 1.0 / 3) * 1.5;
        table.SetTableValue(i, from[0] + u * (to[0] - from[0]), from[1] + u * (to[1] - from[1]), from[2] + u * (to[2] - from[2]), 1.0);
    }
}

void fillCategories(vtkLookupTable& table, const QStringList& names, const QList<QColor>& colours) {
    table.ResetAnnotations();
    table.SetScaleToLinear();
    table.IndexedLookupOn();
    const int n = static_cast<int>(std::min(names.size(), colours.size()));
    table.SetNumberOfTableValues(std::max(1, n));
    for (int i = 0; i < n; ++i) {
        table.SetTableValue(i, colours[i].redF(), colours[i].greenF(), colours[i].blueF(), 1.0);
        table.SetAnnotation(vtkVariant(i), names[i].toUtf8().constData());
    }
    table.SetTableRange(0, std::max(1, n - 1));
}

void clearCategories(vtkLookupTable& table) {
    table.ResetAnnotations();
    table.IndexedLookupOff();
}

}  // namespace studio
