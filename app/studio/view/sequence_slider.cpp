#include "view/sequence_slider.h"

#include <QPainter>
#include <QStyle>
#include <QStyleOptionSlider>

namespace studio {

SequenceSlider::SequenceSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {}

void SequenceSlider::setBoundaries(const QList<int>& firstFrames) {
    if (firstFrames == boundaries_) return;
    boundaries_ = firstFrames;
    update();
}

void SequenceSlider::paintEvent(QPaintEvent* event) {
    QSlider::paintEvent(event);
    if (boundaries_.isEmpty() || maximum() <= minimum()) return;
    QStyleOptionSlider option;
    initStyleOption(&option);
    // Where the style puts the handle's centre for a value: the groove minus the handle's length.
    const QRect handle = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
    const int span = width() - handle.width();
    QPainter painter(this);
    // The text colour: it shows on the filled and the empty part of the groove alike.
    QPen pen(palette().color(QPalette::WindowText));
    pen.setWidth(2);
    painter.setPen(pen);
    for (int frame : boundaries_) {
        const int x = handle.width() / 2 +
                      QStyle::sliderPositionFromValue(minimum(), maximum(), frame, span, option.upsideDown);
        painter.drawLine(x, 1, x, height() - 2);
    }
}

}  // namespace studio
