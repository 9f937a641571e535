// VtkViewWidget's Qt input events passed on to VTK's interactor (mouse and wheel for the camera
// style; keys kept from VTK: only R resets the camera). The rest of the class is in
// vtk_view_widget.cpp.
#include <QEnterEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>

#include "view/vtk_view_widget.h"

namespace studio {

void VtkViewWidget::forwardMouse(QMouseEvent* event, unsigned long vtkEvent) {
    const double dpr = devicePixelRatioF();
    const QPointF position = event->position();
    interactor_->SetEventInformationFlipY(static_cast<int>(position.x() * dpr + 0.5),
                                          static_cast<int>(position.y() * dpr + 0.5),
                                          (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                          (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, 0,
                                          event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
    interactor_->InvokeEvent(vtkEvent, event);
}

void VtkViewWidget::mousePressEvent(QMouseEvent* event) {
    switch (event->button()) {
        case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
        case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
        case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonPressEvent); break;
        default: break;
    }
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event) {
    switch (event->button()) {
        case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
        case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
        case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
        default: break;
    }
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* event) { forwardMouse(event, vtkCommand::MouseMoveEvent); }

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) resetCamera();
}

void VtkViewWidget::wheelEvent(QWheelEvent* event) {
    const double dpr = devicePixelRatioF();
    const QPointF position = event->position();
    interactor_->SetEventInformationFlipY(static_cast<int>(position.x() * dpr + 0.5),
                                          static_cast<int>(position.y() * dpr + 0.5),
                                          (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                          (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
    const int delta = event->angleDelta().y();
    if (delta > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
    if (delta < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
    event->accept();
}

void VtkViewWidget::keyPressEvent(QKeyEvent* event) {
    // VTK's character shortcuts (e/q quit, 3 stereo, w wireframe, ...) are not forwarded.
    if (event->key() == Qt::Key_R && event->modifiers() == Qt::NoModifier) {
        resetCamera();
        return;
    }
    QOpenGLWidget::keyPressEvent(event);
}

void VtkViewWidget::enterEvent(QEnterEvent* event) {
    interactor_->InvokeEvent(vtkCommand::EnterEvent, event);
    QOpenGLWidget::enterEvent(event);
}

void VtkViewWidget::leaveEvent(QEvent* event) {
    interactor_->InvokeEvent(vtkCommand::LeaveEvent, event);
    QOpenGLWidget::leaveEvent(event);
}

}  // namespace studio
