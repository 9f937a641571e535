#pragma once
// A VTK 9.1 render window inside a Qt6 QOpenGLWidget through vtkGenericOpenGLRenderWindow,
// exactly as docs/qt6-vtk.md describes (VTK's own Qt widget is Qt5-only on Debian 12).
// It shows one triangle mesh whose connectivity is set once and whose positions are updated in
// place (vtkPoints::Modified, no new pipeline), optionally coloured by per-triangle or per-vertex
// scalars through a grey-to-blue lookup table with a scalar bar. Handle markers (the Drag tool's
// pinned vertices) are drawn on top of the mesh, and the view maps between widget pixels and the
// scene (projection, picking a vertex, a point in the view plane).
#include <Eigen/Core>
#include <QColor>
#include <QImage>
#include <QList>
#include <QStringList>
#include <QOpenGLWidget>
#include <QRect>
#include <QSize>
#include <QString>
#include <array>
#include <memory>
#include <vector>
#include <vtkSmartPointer.h>

#include "sparsedg/core/mesh.h"

class vtkActor;
class vtkCallbackCommand;
class vtkCellPicker;
class vtkFloatArray;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkLookupTable;
class vtkObject;
class vtkPoints;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace studio {

class TexturedMesh;
class ViewAnnotations;

class VtkViewWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    enum class ScalarLocation { PerTriangle, PerVertex };
    // Linear: grey (0) to blue (maximum). Logarithmic: the kLogDecades decades below the maximum,
    // yellow through red (1% of the maximum) to blue, so that small magnitudes (a component's
    // leaks) are visible; smaller values (and zeros) keep the mesh's grey.
    // Categorical (setCategories): one colour per group and its name in the legend.
    enum class ColourScale { Linear, Logarithmic, Categorical };
    static constexpr int kLogDecades = 3;

    explicit VtkViewWidget(QWidget* parent = nullptr);
    ~VtkViewWidget() override;

    // Sets the mesh. When the connectivity differs from the current one, the cells are rebuilt
    // and the camera is reset; otherwise this is setPositions.
    void setMesh(const sdg::Positions& vertices, const sdg::Triangles& faces);
    // Moves the vertices of the current mesh (same vertex count) and schedules a repaint.
    void setPositions(const sdg::Positions& vertices);
    void clearMesh();
    bool hasMesh() const { return vertexCount_ > 0; }

    // Colours the mesh by `values` (one per triangle or per vertex) on `scale` up to `maximum`.
    void setScalars(const Eigen::VectorXd& values, ScalarLocation location, double maximum, const QString& title,
                    ColourScale scale = ColourScale::Linear);
    // Colours triangle t by `colours[perTriangle[t]]`, the legend one swatch per name (material groups).
    void setCategories(const Eigen::VectorXi& perTriangle, const QStringList& names, const QList<QColor>& colours,
                       const QString& title);
    // The categorical legend's entries and colours (empty unless setCategories is shown).
    const QStringList& legendEntries() const { return categories_; }
    const QList<QColor>& legendColours() const { return categoryColours_; }
    void clearScalars();
    bool hasScalars() const { return scalarsShown_; }
    ColourScale colourScale() const { return colourScale_; }
    // The legend's range and title (the lookup table's).
    double legendMinimum() const;
    double legendMaximum() const;
    QString legendTitle() const;
    QString caption() const;
    // Where the legend and the caption are drawn (widget pixels; empty: hidden): beside the mesh,
    // whose renderer has the rest of the view (ViewAnnotations).
    QRect legendRect() const;
    QRect captionRect() const;
    // A line of text in the top left corner ("" hides it).
    void setCaption(const QString& text);

    // Texture images on the mesh (the input's map_Kd): triangle t shows images[triangleImage[t]]
    // through its corners' `cornerTexcoords` rows of `texcoords` (OBJ's (u, v), v up), -1: the
    // mesh's grey. Kept for the current connectivity (setMesh with other faces drops them); shown
    // only while showTexture(true) and no scalars are shown: colourings take precedence.
    void setTextures(const sdg::Texcoords& texcoords, const sdg::Triangles& cornerTexcoords, const QList<QImage>& images,
                     const Eigen::VectorXi& triangleImage);
    void clearTextures();
    bool hasTextures() const;
    void showTexture(bool on);
    // True when the textured mesh is what is drawn.
    bool textureShown() const;

    // Handle markers: a sphere (constant size on screen) at each target, orange for a target a drag
    // (or a markers file) set, blue for a pin (`pins[i]`: a vertex held where it was), red for
    // `highlighted` (-1: none, the handle being dragged), and a line from each `attached` point
    // (the pinned vertex in the pose) to its target. Empty targets hide them.
    void setHandleMarkers(const sdg::Positions& targets, const sdg::Positions& attached, int highlighted,
                          const std::vector<bool>& pins = {});
    int handleMarkerCount() const { return handleCount_; }
    // The colour of marker i as drawn (RGB), for tests.
    std::array<unsigned char, 3> handleMarkerColour(int i) const;
    static constexpr double kHandleMarkerPixels = 14;

    // Mapping between widget coordinates (logical pixels, origin top left, as QMouseEvent) and
    // the scene through the current camera.
    QPointF project(const Eigen::Vector3d& point) const;
    // The point under `position` on the plane through `through` parallel to the view plane.
    Eigen::Vector3d pointInViewPlane(const QPointF& position, const Eigen::Vector3d& through) const;
    // The vertex of the mesh's front-most triangle under `position` nearest to the picked point;
    // -1 when no triangle is there.
    int pickVertex(const QPointF& position) const;

    // Looks at the whole mesh (along its thinnest axis); until the user moves the camera, the
    // view keeps it fitted when the mesh's viewport changes (a legend or caption appears, a resize).
    void resetCamera();
    bool cameraFitted() const { return cameraFitted_; }
    // What the camera fits besides the mesh shown (the box of every frame of the animation, so
    // that playing it keeps the mesh in view); empty (lo > hi): the mesh alone.
    void setFitBounds(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
    // Makes this view use `other`'s camera; both repaint when either is interacted with.
    void shareCameraWith(VtkViewWidget& other);

    QColor backgroundColor() const { return background_; }
    int paintCount() const { return paintCount_; }
    // Duration of the last paintGL (VTK render and blit), milliseconds.
    double lastPaintMilliseconds() const { return lastPaintMs_; }
    vtkRenderer* renderer() const;
    vtkGenericOpenGLRenderWindow* renderWindow() const;

signals:
    void cameraInteracted();  // the user rotated, panned or zoomed
    void painted();

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

private slots:
    void onContextAboutToBeDestroyed();

private:
    void relayout();
    void fitCamera();
    QRect scaledRect(const QRect& pixels) const;
    static void onRenderWindowEvent(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);
    static void onStyleEvent(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);
    void finalizeVtk();
    void forwardMouse(QMouseEvent* event, unsigned long vtkEvent);
    void updateNormals();
    void updateTexturePositions();
    void updateTextureVisibility();  // the textured parts or the plain actor_
    void resetClippingRange();
    // Widget coordinates to VTK display coordinates (device pixels, origin bottom left) and back.
    Eigen::Vector2d toDisplay(const QPointF& position) const;
    QPointF fromDisplay(double x, double y) const;

    vtkSmartPointer<vtkGenericOpenGLRenderWindow> renderWindow_;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
    vtkSmartPointer<vtkRenderer> renderer_;
    vtkSmartPointer<vtkPolyData> polyData_;
    vtkSmartPointer<vtkPoints> points_;
    vtkSmartPointer<vtkFloatArray> normals_;
    vtkSmartPointer<vtkPolyDataMapper> mapper_;
    vtkSmartPointer<vtkActor> actor_;
    vtkSmartPointer<vtkLookupTable> lookupTable_;
    std::unique_ptr<TexturedMesh> textured_;  // the mesh with its texture images, when it has them
    bool textureWanted_ = false;
    std::unique_ptr<ViewAnnotations> annotations_;
    // The handle markers, in a renderer of the layer above the mesh's (same camera): never hidden.
    vtkSmartPointer<vtkRenderer> overlay_;
    vtkSmartPointer<vtkPolyData> handlePoints_;
    vtkSmartPointer<vtkPolyData> handleLinks_;
    vtkSmartPointer<vtkActor> handleActor_;
    vtkSmartPointer<vtkActor> linkActor_;
    vtkSmartPointer<vtkCellPicker> picker_;
    int handleCount_ = 0;
    vtkSmartPointer<vtkCallbackCommand> windowObserver_;
    vtkSmartPointer<vtkCallbackCommand> styleObserver_;
    sdg::Triangles faces_;
    int vertexCount_ = 0;
    bool glReady_ = false;
    bool inPaint_ = false;
    int paintCount_ = 0;
    double lastPaintMs_ = 0;
    QColor background_{QColor(250, 250, 252)};
    QStringList categories_;
    QList<QColor> categoryColours_;
    ColourScale colourScale_ = ColourScale::Linear;
    bool scalarsShown_ = false;
    Eigen::Vector3d fitLo_{1, 1, 1}, fitHi_{0, 0, 0};
    bool cameraFitted_ = true;  // the camera is resetCamera's, not moved by the user since
    std::array<double, 4> fittedViewport_{};
    QSize fittedSize_;
};

}  // namespace studio
