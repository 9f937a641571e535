#include "view/vtk_view_widget.h"

#include <QElapsedTimer>
#include <algorithm>
#include <QEnterEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>
#include <cmath>
#include <qopengl.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkIdTypeArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "view/colour_tables.h"
#include "view/textured_mesh.h"
#include "view/view_annotations.h"

namespace studio {

namespace {

const unsigned char kHandleColour[3] = {245, 140, 20};        // orange
const unsigned char kHighlightedHandleColour[3] = {215, 25, 60};  // red: the handle being dragged
const unsigned char kPinColour[3] = {40, 110, 220};               // blue: a pin, held where it was

}  // namespace

VtkViewWidget::VtkViewWidget(QWidget* parent) : QOpenGLWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(160, 120);

    renderWindow_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    renderWindow_->SetFrameBlitModeToNoBlit();
    renderWindow_->SetMultiSamples(0);
    renderWindow_->SetReadyForRendering(false);

    textured_ = std::make_unique<TexturedMesh>();
    annotations_ = std::make_unique<ViewAnnotations>();  // first: it clears the window around the mesh
    annotations_->renderer()->SetBackground(background_.redF(), background_.greenF(), background_.blueF());
    renderWindow_->AddRenderer(annotations_->renderer());
    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    renderer_->SetBackground(background_.redF(), background_.greenF(), background_.blueF());
    renderWindow_->AddRenderer(renderer_);
    // Key, fill and back lights that follow the camera: shapes read better than with a headlight.
    auto lights = vtkSmartPointer<vtkLightKit>::New();
    lights->AddLightsToRenderer(renderer_);

    interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    interactor_->SetRenderWindow(renderWindow_);
    auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
    interactor_->SetInteractorStyle(style);
    // Rendering happens in paintGL only: the style's Render() calls are replaced by update().
    interactor_->EnableRenderOff();
    interactor_->Initialize();

    windowObserver_ = vtkSmartPointer<vtkCallbackCommand>::New();
    windowObserver_->SetClientData(this);
    windowObserver_->SetCallback(&VtkViewWidget::onRenderWindowEvent);
    renderWindow_->AddObserver(vtkCommand::WindowMakeCurrentEvent, windowObserver_);
    renderWindow_->AddObserver(vtkCommand::WindowIsCurrentEvent, windowObserver_);
    renderWindow_->AddObserver(vtkCommand::WindowFrameEvent, windowObserver_);

    styleObserver_ = vtkSmartPointer<vtkCallbackCommand>::New();
    styleObserver_->SetClientData(this);
    styleObserver_->SetCallback(&VtkViewWidget::onStyleEvent);
    style->AddObserver(vtkCommand::StartInteractionEvent, styleObserver_);
    style->AddObserver(vtkCommand::InteractionEvent, styleObserver_);
    style->AddObserver(vtkCommand::EndInteractionEvent, styleObserver_);

    points_ = vtkSmartPointer<vtkPoints>::New();
    points_->SetDataTypeToFloat();
    normals_ = vtkSmartPointer<vtkFloatArray>::New();
    normals_->SetNumberOfComponents(3);
    normals_->SetName("Normals");
    polyData_ = vtkSmartPointer<vtkPolyData>::New();
    polyData_->SetPoints(points_);
    polyData_->GetPointData()->SetNormals(normals_);

    lookupTable_ = vtkSmartPointer<vtkLookupTable>::New();
    fillGreyToBlue(*lookupTable_);
    lookupTable_->SetBelowRangeColor(kMeshGrey, kMeshGrey, kMeshGrey, 1.0);

    mapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper_->SetInputData(polyData_);
    mapper_->SetLookupTable(lookupTable_);
    mapper_->ScalarVisibilityOff();
    mapper_->SetColorModeToMapScalars();

    actor_ = vtkSmartPointer<vtkActor>::New();
    actor_->SetMapper(mapper_);
    actor_->GetProperty()->SetColor(kMeshGrey, kMeshGrey, kMeshGrey);
    actor_->GetProperty()->SetSpecular(0.15);
    actor_->GetProperty()->SetSpecularPower(20.0);
    actor_->SetVisibility(false);
    renderer_->AddActor(actor_);

    // Layer 1 keeps layer 0's colours and clears only the depth: the markers are drawn over the mesh.
    renderWindow_->SetNumberOfLayers(2);
    overlay_ = vtkSmartPointer<vtkRenderer>::New();
    overlay_->SetLayer(1);
    overlay_->InteractiveOff();
    overlay_->SetActiveCamera(renderer_->GetActiveCamera());
    renderWindow_->AddRenderer(overlay_);
    annotations_->setLookupTable(lookupTable_);
    handlePoints_ = vtkSmartPointer<vtkPolyData>::New();
    auto handleMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    handleMapper->SetInputData(handlePoints_);
    handleMapper->SetColorModeToDirectScalars();
    handleMapper->SetScalarModeToUsePointData();
    handleMapper->ScalarVisibilityOn();
    handleActor_ = vtkSmartPointer<vtkActor>::New();
    handleActor_->SetMapper(handleMapper);
    handleActor_->GetProperty()->SetRenderPointsAsSpheres(true);
    handleActor_->GetProperty()->SetPointSize(static_cast<float>(kHandleMarkerPixels));
    handleActor_->GetProperty()->SetSpecular(0.4);
    handleActor_->SetVisibility(false);
    handleActor_->PickableOff();
    overlay_->AddActor(handleActor_);
    handleLinks_ = vtkSmartPointer<vtkPolyData>::New();
    auto linkMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    linkMapper->SetInputData(handleLinks_);
    linkMapper->ScalarVisibilityOff();
    linkActor_ = vtkSmartPointer<vtkActor>::New();
    linkActor_->SetMapper(linkMapper);
    linkActor_->GetProperty()->SetColor(0.35, 0.2, 0.1);
    linkActor_->GetProperty()->SetLineWidth(2.0f);
    linkActor_->GetProperty()->LightingOff();
    linkActor_->SetVisibility(false);
    linkActor_->PickableOff();
    overlay_->AddActor(linkActor_);

    picker_ = vtkSmartPointer<vtkCellPicker>::New();
    picker_->PickFromListOn();
    picker_->AddPickList(actor_);
    picker_->SetTolerance(1e-6);
}

VtkViewWidget::~VtkViewWidget() {
    makeCurrent();
    finalizeVtk();
    doneCurrent();
    renderWindow_->RemoveObserver(windowObserver_);
    if (auto* style = interactor_->GetInteractorStyle()) style->RemoveObserver(styleObserver_);
}

vtkRenderer* VtkViewWidget::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return renderWindow_; }

void VtkViewWidget::onRenderWindowEvent(vtkObject*, unsigned long eventId, void* clientData, void* callData) {
    auto* self = static_cast<VtkViewWidget*>(clientData);
    QOpenGLContext* context = self->context();
    switch (eventId) {
        case vtkCommand::WindowMakeCurrentEvent:
            // Not QOpenGLWidget::makeCurrent(): that would also bind the widget's framebuffer
            // behind VTK's back (docs/qt6-vtk.md, point 3).
            if (context && context->surface()) context->makeCurrent(context->surface());
            break;
        case vtkCommand::WindowIsCurrentEvent:
            *static_cast<bool*>(callData) = context && QOpenGLContext::currentContext() == context;
            break;
        case vtkCommand::WindowFrameEvent:
            if (!self->inPaint_) self->update();
            break;
        default:
            break;
    }
}

void VtkViewWidget::onStyleEvent(vtkObject*, unsigned long, void* clientData, void*) {
    auto* self = static_cast<VtkViewWidget*>(clientData);
    self->cameraFitted_ = false;  // the user's camera from now on
    self->update();
    emit self->cameraInteracted();
}

void VtkViewWidget::initializeGL() {
    if (!context()) return;
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkViewWidget::onContextAboutToBeDestroyed,
            Qt::UniqueConnection);
    const double dpr = devicePixelRatioF();
    renderWindow_->SetSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
    vtkOpenGLState* state = renderWindow_->GetState();
    state->Reset();
    state->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS
    renderWindow_->SetReadyForRendering(true);
    renderWindow_->SetOwnContext(0);
    renderWindow_->OpenGLInitContext();
    glReady_ = true;
}

void VtkViewWidget::onContextAboutToBeDestroyed() {
    makeCurrent();
    finalizeVtk();
    doneCurrent();
}

void VtkViewWidget::finalizeVtk() {
    if (!glReady_) return;
    renderWindow_->Finalize();
    renderWindow_->SetReadyForRendering(false);
    glReady_ = false;
}

void VtkViewWidget::resizeGL(int, int) {
    const double dpr = devicePixelRatioF();
    interactor_->UpdateSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
    relayout();
}

void VtkViewWidget::paintGL() {
    if (!glReady_) return;
    QElapsedTimer timer;
    timer.start();
    inPaint_ = true;
    const double dpr = devicePixelRatioF();
    const int w = static_cast<int>(width() * dpr), h = static_cast<int>(height() * dpr);
    if (renderWindow_->GetSize()[0] != w || renderWindow_->GetSize()[1] != h) interactor_->UpdateSize(w, h);

    vtkOpenGLState* state = renderWindow_->GetState();
    state->Reset();
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);
    if (hasMesh()) resetClippingRange();
    renderWindow_->Render();

    // Blit VTK's display framebuffer into the widget's framebuffer.
    makeCurrent();
    int last[2] = {w, h};
    if (vtkOpenGLFramebufferObject* fbo = renderWindow_->GetRenderFramebuffer()) fbo->GetLastSize(last);
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    state->vtkglDrawBuffer(GL_COLOR_ATTACHMENT0);
    state->vtkglViewport(0, 0, w, h);
    state->vtkglScissor(0, 0, w, h);
    renderWindow_->BlitDisplayFramebuffer(0, 0, 0, last[0], last[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    // Opaque alpha, or Mesa blends the widget with what is behind it.
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->Pop();
    inPaint_ = false;
    lastPaintMs_ = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    ++paintCount_;
    emit painted();
}

void VtkViewWidget::resetClippingRange() {
    double bounds[6];
    renderer_->ComputeVisiblePropBounds(bounds);
    if (handleCount_ > 0) {  // the markers share the camera and may leave the mesh's box
        double markers[6];
        handlePoints_->GetBounds(markers);
        for (int axis = 0; axis < 3; ++axis) {
            bounds[2 * axis] = std::min(bounds[2 * axis], markers[2 * axis]);
            bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], markers[2 * axis + 1]);
        }
    }
    if (bounds[0] <= bounds[1]) {
        renderer_->ResetCameraClippingRange(bounds);
    } else {
        renderer_->ResetCameraClippingRange();
    }
}

void VtkViewWidget::setHandleMarkers(const sdg::Positions& targets, const sdg::Positions& attached, int highlighted,
                                     const std::vector<bool>& pins) {
    const int n = static_cast<int>(targets.rows());
    const bool linked = attached.rows() == targets.rows();
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    colours->SetName("colours");
    auto linkPoints = vtkSmartPointer<vtkPoints>::New();
    linkPoints->SetDataTypeToDouble();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    for (int i = 0; i < n; ++i) {
        points->InsertNextPoint(targets(i, 0), targets(i, 1), targets(i, 2));
        verts->InsertNextCell(1);
        verts->InsertCellPoint(i);
        const bool pin = static_cast<size_t>(i) < pins.size() && pins[static_cast<size_t>(i)];
        colours->InsertNextTypedTuple(i == highlighted ? kHighlightedHandleColour : pin ? kPinColour : kHandleColour);
        if (linked && (attached.row(i) - targets.row(i)).squaredNorm() > 0) {
            const vtkIdType a = linkPoints->InsertNextPoint(targets(i, 0), targets(i, 1), targets(i, 2));
            const vtkIdType b = linkPoints->InsertNextPoint(attached(i, 0), attached(i, 1), attached(i, 2));
            lines->InsertNextCell(2);
            lines->InsertCellPoint(a);
            lines->InsertCellPoint(b);
        }
    }
    handlePoints_->SetPoints(points);
    handlePoints_->SetVerts(verts);
    handlePoints_->GetPointData()->SetScalars(colours);
    handleLinks_->SetPoints(linkPoints);
    handleLinks_->SetLines(lines);
    handleActor_->GetProperty()->SetPointSize(static_cast<float>(kHandleMarkerPixels * devicePixelRatioF()));
    handleCount_ = n;
    handleActor_->SetVisibility(n > 0);
    linkActor_->SetVisibility(lines->GetNumberOfCells() > 0);
    update();
}

std::array<unsigned char, 3> VtkViewWidget::handleMarkerColour(int i) const {
    std::array<unsigned char, 3> rgb{0, 0, 0};
    auto* colours = vtkUnsignedCharArray::SafeDownCast(handlePoints_->GetPointData()->GetScalars());
    if (colours && i >= 0 && i < colours->GetNumberOfTuples()) colours->GetTypedTuple(i, rgb.data());
    return rgb;
}

Eigen::Vector2d VtkViewWidget::toDisplay(const QPointF& position) const {
    const double dpr = devicePixelRatioF();
    return {position.x() * dpr, static_cast<int>(height() * dpr) - position.y() * dpr};
}

QPointF VtkViewWidget::fromDisplay(double x, double y) const {
    const double dpr = devicePixelRatioF();
    return {x / dpr, (static_cast<int>(height() * dpr) - y) / dpr};
}

QPointF VtkViewWidget::project(const Eigen::Vector3d& point) const {
    renderer_->SetWorldPoint(point.x(), point.y(), point.z(), 1.0);
    renderer_->WorldToDisplay();
    double display[3];
    renderer_->GetDisplayPoint(display);
    return fromDisplay(display[0], display[1]);
}

Eigen::Vector3d VtkViewWidget::pointInViewPlane(const QPointF& position, const Eigen::Vector3d& through) const {
    const Eigen::Vector2d d = toDisplay(position);
    auto worldAt = [&](double depth) {
        renderer_->SetDisplayPoint(d.x(), d.y(), depth);
        renderer_->DisplayToWorld();
        double w[4];
        renderer_->GetWorldPoint(w);
        const double h = w[3] != 0 ? w[3] : 1.0;
        return Eigen::Vector3d(w[0] / h, w[1] / h, w[2] / h);
    };
    // The ray under the cursor (near to far plane) meets the plane at `through`.
    const Eigen::Vector3d nearPoint = worldAt(0.0), farPoint = worldAt(1.0);
    double normal[3];
    renderer_->GetActiveCamera()->GetDirectionOfProjection(normal);
    const Eigen::Vector3d n(normal[0], normal[1], normal[2]);
    const double along = n.dot(farPoint - nearPoint);
    if (std::abs(along) < 1e-300) return through;
    return nearPoint + (n.dot(through - nearPoint) / along) * (farPoint - nearPoint);
}

int VtkViewWidget::pickVertex(const QPointF& position) const {
    if (!hasMesh()) return -1;
    const Eigen::Vector2d d = toDisplay(position);
    if (!picker_->Pick(d.x(), d.y(), 0.0, renderer_)) return -1;
    vtkIdType cell = picker_->GetCellId();
    textured_->triangleOf(picker_->GetActor(), cell, &cell);  // a textured part's cells are some of the triangles
    if (cell < 0 || cell >= faces_.rows()) return -1;
    double picked[3];
    picker_->GetPickPosition(picked);
    int best = -1;
    double bestDistance = 0;
    for (int c = 0; c < 3; ++c) {
        const int v = faces_(cell, c);
        double p[3];
        points_->GetPoint(v, p);
        const double distance = (p[0] - picked[0]) * (p[0] - picked[0]) + (p[1] - picked[1]) * (p[1] - picked[1]) +
                                (p[2] - picked[2]) * (p[2] - picked[2]);
        if (best < 0 || distance < bestDistance) best = v, bestDistance = distance;
    }
    return best;
}

void VtkViewWidget::setMesh(const sdg::Positions& vertices, const sdg::Triangles& faces) {
    if (vertices.rows() == vertexCount_ && faces.rows() == faces_.rows() && faces == faces_) {
        setPositions(vertices);
        return;
    }
    clearTextures();  // they were the other connectivity's
    faces_ = faces;
    vertexCount_ = static_cast<int>(vertices.rows());
    auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
    auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
    offsets->SetNumberOfValues(faces.rows() + 1);
    connectivity->SetNumberOfValues(faces.rows() * 3);
    for (Eigen::Index i = 0; i < faces.rows(); ++i) {
        offsets->SetValue(i, 3 * i);
        for (int c = 0; c < 3; ++c) connectivity->SetValue(3 * i + c, faces(i, c));
    }
    offsets->SetValue(faces.rows(), 3 * faces.rows());
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, connectivity);
    polyData_->SetPolys(cells);
    points_->SetNumberOfPoints(vertexCount_);
    normals_->SetNumberOfTuples(vertexCount_);
    clearScalars();
    actor_->SetVisibility(vertexCount_ > 0);
    setPositions(vertices);
    resetCamera();
}

void VtkViewWidget::clearMesh() {
    clearTextures();
    faces_.resize(0, 3);
    vertexCount_ = 0;
    polyData_->SetPolys(vtkSmartPointer<vtkCellArray>::New());
    points_->SetNumberOfPoints(0);
    normals_->SetNumberOfTuples(0);
    clearScalars();
    actor_->SetVisibility(false);
    handleCount_ = 0;
    handleActor_->SetVisibility(false);
    linkActor_->SetVisibility(false);
    polyData_->Modified();
    update();
}

void VtkViewWidget::setPositions(const sdg::Positions& vertices) {
    if (vertices.rows() != vertexCount_ || vertexCount_ == 0) return;
    float* p = static_cast<vtkFloatArray*>(points_->GetData())->GetPointer(0);
    for (int v = 0; v < vertexCount_; ++v) {
        p[3 * v + 0] = static_cast<float>(vertices(v, 0));
        p[3 * v + 1] = static_cast<float>(vertices(v, 1));
        p[3 * v + 2] = static_cast<float>(vertices(v, 2));
    }
    points_->GetData()->Modified();
    points_->Modified();
    updateNormals();
    updateTexturePositions();
    update();
}

void VtkViewWidget::setTextures(const sdg::Texcoords& texcoords, const sdg::Triangles& cornerTexcoords, const QList<QImage>& images,
                                const Eigen::VectorXi& triangleImage) {
    textured_->build(renderer_, picker_, faces_, texcoords, cornerTexcoords, images, triangleImage);
    updateTexturePositions();
    updateTextureVisibility();
}

void VtkViewWidget::clearTextures() {
    textured_->clear();
    updateTextureVisibility();
}

bool VtkViewWidget::hasTextures() const { return !textured_->empty(); }

void VtkViewWidget::showTexture(bool on) {
    textureWanted_ = on;
    updateTextureVisibility();
}

bool VtkViewWidget::textureShown() const { return textured_->visible(); }

void VtkViewWidget::updateTextureVisibility() {
    const bool textured = textureWanted_ && !textured_->empty() && !scalarsShown_ && vertexCount_ > 0;
    textured_->setVisible(textured);
    actor_->SetVisibility(vertexCount_ > 0 && !textured);
    update();
}

void VtkViewWidget::updateTexturePositions() {
    if (textured_->empty()) return;
    textured_->follow(static_cast<vtkFloatArray*>(points_->GetData())->GetPointer(0), normals_->GetPointer(0));
}

void VtkViewWidget::updateNormals() {
    const float* p = static_cast<vtkFloatArray*>(points_->GetData())->GetPointer(0);
    float* n = normals_->GetPointer(0);
    std::fill(n, n + 3 * vertexCount_, 0.0f);
    for (Eigen::Index i = 0; i < faces_.rows(); ++i) {
        const int a = faces_(i, 0), b = faces_(i, 1), c = faces_(i, 2);
        const float e1[3] = {p[3 * b] - p[3 * a], p[3 * b + 1] - p[3 * a + 1], p[3 * b + 2] - p[3 * a + 2]};
        const float e2[3] = {p[3 * c] - p[3 * a], p[3 * c + 1] - p[3 * a + 1], p[3 * c + 2] - p[3 * a + 2]};
        const float cross[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        for (int v : {a, b, c}) {
            n[3 * v] += cross[0];
            n[3 * v + 1] += cross[1];
            n[3 * v + 2] += cross[2];
        }
    }
    for (int v = 0; v < vertexCount_; ++v) {
        float* m = n + 3 * v;
        const float length = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
        if (length > 0) {
            m[0] /= length;
            m[1] /= length;
            m[2] /= length;
        }
    }
    normals_->Modified();
}

void VtkViewWidget::setScalars(const Eigen::VectorXd& values, ScalarLocation location, double maximum,
                               const QString& title, ColourScale scale) {
    const bool perTriangle = location == ScalarLocation::PerTriangle;
    const Eigen::Index expected = perTriangle ? faces_.rows() : vertexCount_;
    if (values.size() != expected || expected == 0) {
        clearScalars();
        return;
    }
    const bool logarithmic = scale == ColourScale::Logarithmic;
    const double top = maximum > 0 ? maximum : 1.0;
    const double bottom = logarithmic ? top * std::pow(10.0, -kLogDecades) : 0.0;
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName("magnitude");
    array->SetNumberOfValues(values.size());
    // On the log scale VTK maps zero to the lowest colour: values below the range are moved
    // clearly below it, where the below-range colour (the mesh's grey) applies.
    for (Eigen::Index i = 0; i < values.size(); ++i)
        array->SetValue(i, static_cast<float>(logarithmic && values[i] < bottom ? 0.1 * bottom : values[i]));
    polyData_->GetCellData()->SetScalars(perTriangle ? array.Get() : nullptr);
    polyData_->GetPointData()->SetScalars(perTriangle ? nullptr : array.Get());
    clearCategories(*lookupTable_);
    if (logarithmic) {
        fillLeakRamp(*lookupTable_);
        lookupTable_->SetScaleToLog10();
    } else {
        lookupTable_->SetScaleToLinear();
        fillGreyToBlue(*lookupTable_);
    }
    lookupTable_->SetUseBelowRangeColor(logarithmic);
    colourScale_ = scale;
    scalarsShown_ = true;
    lookupTable_->SetTableRange(bottom, top);
    mapper_->SetScalarRange(bottom, top);
    if (perTriangle) {
        mapper_->SetScalarModeToUseCellData();
    } else {
        mapper_->SetScalarModeToUsePointData();
    }
    mapper_->ScalarVisibilityOn();
    updateTextureVisibility();
    annotations_->showLegend(title, logarithmic ? kLogDecades + 1 : 5, logarithmic);  // log: one label per decade
    relayout();
    update();
}

void VtkViewWidget::setCategories(const Eigen::VectorXi& perTriangle, const QStringList& names, const QList<QColor>& colours,
                                  const QString& title) {
    if (perTriangle.size() != faces_.rows() || faces_.rows() == 0 || names.isEmpty()) {
        clearScalars();
        return;
    }
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName("category");
    array->SetNumberOfValues(perTriangle.size());
    for (Eigen::Index i = 0; i < perTriangle.size(); ++i) array->SetValue(i, static_cast<float>(perTriangle[i]));
    polyData_->GetCellData()->SetScalars(array);
    polyData_->GetPointData()->SetScalars(nullptr);
    fillCategories(*lookupTable_, names, colours);
    lookupTable_->SetUseBelowRangeColor(false);
    colourScale_ = ColourScale::Categorical;
    scalarsShown_ = true;
    categories_ = names;
    categoryColours_ = colours;
    mapper_->SetScalarRange(0, std::max<qsizetype>(1, names.size() - 1));
    mapper_->SetScalarModeToUseCellData();
    mapper_->ScalarVisibilityOn();
    updateTextureVisibility();
    annotations_->showCategories(title, names);
    relayout();
    update();
}

void VtkViewWidget::clearScalars() {
    polyData_->GetCellData()->SetScalars(nullptr);
    polyData_->GetPointData()->SetScalars(nullptr);
    mapper_->ScalarVisibilityOff();
    clearCategories(*lookupTable_);
    categories_.clear();
    categoryColours_.clear();
    annotations_->hideLegend();
    scalarsShown_ = false;
    updateTextureVisibility();
    relayout();
    update();
}

double VtkViewWidget::legendMinimum() const { return lookupTable_->GetTableRange()[0]; }
double VtkViewWidget::legendMaximum() const { return lookupTable_->GetTableRange()[1]; }
QString VtkViewWidget::legendTitle() const { return annotations_->legendTitle(); }
QString VtkViewWidget::caption() const { return annotations_->caption(); }
QRect VtkViewWidget::legendRect() const { return scaledRect(annotations_->legendRect()); }
QRect VtkViewWidget::captionRect() const { return scaledRect(annotations_->captionRect()); }

QRect VtkViewWidget::scaledRect(const QRect& pixels) const {
    const double dpr = devicePixelRatioF();
    return QRectF(pixels.x() / dpr, pixels.y() / dpr, pixels.width() / dpr, pixels.height() / dpr).toAlignedRect();
}

void VtkViewWidget::setCaption(const QString& text) {
    if (text == annotations_->caption()) return;
    annotations_->setCaption(text);
    relayout();
    update();
}

// The legend and the caption take their room; the mesh (and the handles over it) get the rest.
// A camera that is still the fitted one is fitted again to the mesh's new viewport, or a legend
// that takes its column after the fit would leave the mesh cut at the right until Home.
void VtkViewWidget::relayout() {
    const double dpr = devicePixelRatioF();
    const QSize size(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
    const std::array<double, 4> mesh = annotations_->layout(size.width(), size.height());
    renderer_->SetViewport(mesh[0], mesh[1], mesh[2], mesh[3]);
    overlay_->SetViewport(mesh[0], mesh[1], mesh[2], mesh[3]);
    if (mesh == fittedViewport_ && size == fittedSize_) return;
    fittedViewport_ = mesh;
    fittedSize_ = size;
    if (cameraFitted_ && hasMesh()) fitCamera();
}

void VtkViewWidget::resetCamera() {
    fitCamera();
    cameraFitted_ = true;
    emit cameraInteracted();
}

void VtkViewWidget::setFitBounds(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    fitLo_ = lo;
    fitHi_ = hi;
}

void VtkViewWidget::fitCamera() {
    vtkCamera* camera = renderer_->GetActiveCamera();
    // Look along the axis in which the mesh is thinnest (the view with the largest silhouette),
    // from its positive side, with y up unless y is that axis (then z).
    int viewAxis = 2;
    double bounds[6] = {0, -1, 0, -1, 0, -1};
    if (vertexCount_ > 0) {
        points_->GetBounds(bounds);
        if ((fitLo_.array() <= fitHi_.array()).all())
            for (int axis = 0; axis < 3; ++axis) {
                bounds[2 * axis] = std::min(bounds[2 * axis], fitLo_[axis]);
                bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], fitHi_[axis]);
            }
        const double extent[3] = {bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]};
        viewAxis = extent[0] < extent[1] ? (extent[0] < extent[2] ? 0 : 2) : (extent[1] < extent[2] ? 1 : 2);
    }
    double position[3] = {0, 0, 0}, up[3] = {0, 0, 0};
    position[viewAxis] = 1.0;
    up[viewAxis == 1 ? 2 : 1] = 1.0;
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(position);
    camera->SetViewUp(up);
    if (vertexCount_ > 0) {
        renderer_->ResetCamera(bounds);
    } else {
        renderer_->ResetCamera();
    }
    update();
}

void VtkViewWidget::shareCameraWith(VtkViewWidget& other) {
    renderer_->SetActiveCamera(other.renderer_->GetActiveCamera());
    overlay_->SetActiveCamera(other.renderer_->GetActiveCamera());
    // One camera: fitted, or the user's, for both.
    connect(&other, &VtkViewWidget::cameraInteracted, this, [this, &other]() {
        cameraFitted_ = other.cameraFitted_;
        update();
    });
    connect(this, &VtkViewWidget::cameraInteracted, &other, [this, &other]() {
        other.cameraFitted_ = cameraFitted_;
        other.update();
    });
    update();
}

}  // namespace studio
