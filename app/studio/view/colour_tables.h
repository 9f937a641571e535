#pragma once
// The view's lookup tables: grey to blue (magnitudes), the log ramp (small magnitudes), and the
// categorical one (material groups: one swatch and one name per group, no in-between colours).
#include <QColor>
#include <QList>
#include <QStringList>

class vtkLookupTable;

namespace studio {

constexpr double kMeshGrey = 0.74;

void fillGreyToBlue(vtkLookupTable& table);
// Yellow (the lowest decade) through red (1% of the maximum, a third up the log scale) to blue.
void fillLeakRamp(vtkLookupTable& table);
// Value i is `colours[i]`, named `names[i]` in the legend (an indexed lookup).
void fillCategories(vtkLookupTable& table, const QStringList& names, const QList<QColor>& colours);
// Back to a continuous table (no indexed lookup, no names).
void clearCategories(vtkLookupTable& table);

}  // namespace studio
