#pragma once
// The 3D view's legend (the colour scale, right) and caption (what is shown, top), laid out in
// pixels beside the mesh, never over it: they sit in a renderer of the whole window that draws
// first (layer 0, the view's background), and layout() gives back the part of the window that
// is left for the mesh's renderers. The
// caption is wrapped at word boundaries to the view's width, the legend's title to its column;
// the column is as wide as its title's longest word and its labels need.
#include <QRect>
#include <QString>
#include <QStringList>
#include <array>
#include <vtkSmartPointer.h>

class vtkLookupTable;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace studio {

class ViewAnnotations {
public:
    ViewAnnotations();
    ~ViewAnnotations();

    // Add it to the render window before the mesh's renderer (it clears the whole window).
    vtkRenderer* renderer() const { return renderer_; }
    void setLookupTable(vtkLookupTable* table);

    // The legend with `labels` labels; `belowRange`: a swatch for values under the range.
    void showLegend(const QString& title, int labels, bool belowRange);
    // A categorical legend: one swatch per name (the lookup table is indexed, fillCategories).
    void showCategories(const QString& title, const QStringList& names);
    void hideLegend();
    bool legendVisible() const;
    QString legendTitle() const { return title_; }
    void setCaption(const QString& text);  // "" hides it; "\n" starts a line
    QString caption() const { return caption_; }

    // Lays out both for a window of `width` x `height` pixels; the mesh's viewport (normalised
    // x0, y0, x1, y1) is what they leave.
    std::array<double, 4> layout(int width, int height);
    // Where they are after the last layout, in window pixels from the top left (empty: hidden).
    QRect legendRect() const;
    QRect captionRect() const;

private:
    vtkSmartPointer<vtkRenderer> renderer_;
    vtkSmartPointer<vtkScalarBarActor> bar_;
    vtkSmartPointer<vtkTextActor> captionActor_;
    QString title_;
    QStringList entries_;  // a categorical legend's names (its column fits them)
    QString caption_;
    QRect legendRect_;
    QRect captionRect_;
};

}  // namespace studio
