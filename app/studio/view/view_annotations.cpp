#include "view/view_annotations.h"

#include <QStringList>
#include <algorithm>
#include <string>
#include <vtkCoordinate.h>
#include <vtkLookupTable.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

namespace studio {

namespace {

constexpr int kMargin = 8;         // pixels around the legend and the caption
constexpr int kBarPixels = 22;     // the colour bar's thickness
constexpr int kLegendHeightShare = 80;  // percent of the view's height
constexpr int kTitleGap = 8;       // pixels between the legend's title and its top label
constexpr int kCaptionLines = 3;   // lines the caption band keeps room for

// Width and height in pixels of `text` drawn with `property` at `dpi` (0 x 0 when it cannot be
// measured). A text actor draws at its render window's DPI (72 unless set), so the caption is
// measured at that; the legend's column keeps 96, the room the scalar bar fits its labels into.
QSize textSize(vtkTextProperty* property, const QString& text, int dpi = 96) {
    int box[4] = {0, 0, 0, 0};
    vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
    if (!renderer || text.isEmpty() || !renderer->GetBoundingBox(property, text.toUtf8().toStdString(), box, dpi)) return {};
    return {box[1] - box[0] + 1, box[3] - box[2] + 1};
}

// `text` with its lines broken at spaces so that each fits `width` pixels (a word longer than that
// keeps a line of its own), measured at `dpi`.
QString wrapped(vtkTextProperty* property, const QString& text, int width, int dpi = 96) {
    QStringList out;
    for (const QString& paragraph : text.split(QLatin1Char('\n'))) {
        QString line;
        for (const QString& word : paragraph.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
            const QString longer = line.isEmpty() ? word : line + QLatin1Char(' ') + word;
            if (!line.isEmpty() && textSize(property, longer, dpi).width() > width) {
                out << line;
                line = word;
            } else {
                line = longer;
            }
        }
        out << line;
    }
    return out.join(QLatin1Char('\n'));
}

void styleText(vtkTextProperty* text, int size) {
    text->SetColor(0.15, 0.15, 0.2);
    text->ShadowOff();
    text->ItalicOff();
    text->BoldOff();
    text->SetFontSize(size);
}

}  // namespace

ViewAnnotations::ViewAnnotations() {
    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    renderer_->InteractiveOff();

    bar_ = vtkSmartPointer<vtkScalarBarActor>::New();
    bar_->SetNumberOfLabels(5);
    bar_->SetLabelFormat("%.3g");
    bar_->SetOrientationToVertical();
    bar_->UnconstrainedFontSizeOn();
    bar_->SetTextPositionToPrecedeScalarBar();  // labels left of the bar, inside the column
    bar_->SetVerticalTitleSeparation(kTitleGap);
    // The log scale's below-range swatch: values under 1/1000 of the peak, shown grey.
    bar_->SetBelowRangeAnnotation("less");
    for (vtkTextProperty* text : {bar_->GetTitleTextProperty(), bar_->GetLabelTextProperty(), bar_->GetAnnotationTextProperty()})
        styleText(text, 13);
    bar_->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    bar_->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
    bar_->GetPosition2Coordinate()->SetReferenceCoordinate(nullptr);
    bar_->SetVisibility(false);
    renderer_->AddActor2D(bar_);

    captionActor_ = vtkSmartPointer<vtkTextActor>::New();
    styleText(captionActor_->GetTextProperty(), 15);
    captionActor_->GetTextProperty()->SetVerticalJustificationToTop();
    captionActor_->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    captionActor_->SetVisibility(false);
    renderer_->AddActor2D(captionActor_);
}

ViewAnnotations::~ViewAnnotations() = default;

void ViewAnnotations::setLookupTable(vtkLookupTable* table) { bar_->SetLookupTable(table); }

void ViewAnnotations::showLegend(const QString& title, int labels, bool belowRange) {
    title_ = title;
    entries_.clear();
    bar_->SetNumberOfLabels(labels);
    bar_->SetDrawBelowRangeSwatch(belowRange);
    bar_->SetVisibility(true);
}

void ViewAnnotations::showCategories(const QString& title, const QStringList& names) {
    title_ = title;
    entries_ = names;
    bar_->SetNumberOfLabels(0);  // the swatches' names only, no numbers
    bar_->SetDrawBelowRangeSwatch(false);
    bar_->SetVisibility(true);
}

void ViewAnnotations::hideLegend() { bar_->SetVisibility(false); }

bool ViewAnnotations::legendVisible() const { return bar_->GetVisibility() != 0; }

void ViewAnnotations::setCaption(const QString& text) {
    caption_ = text;
    captionActor_->SetVisibility(!text.isEmpty());
}

std::array<double, 4> ViewAnnotations::layout(int width, int height) {
    std::array<double, 4> mesh = {0.0, 0.0, 1.0, 1.0};
    legendRect_ = captionRect_ = QRect();
    if (width <= 0 || height <= 0) return mesh;

    int captionHeight = 0;
    if (captionActor_->GetVisibility()) {
        vtkRenderWindow* window = renderer_->GetRenderWindow();
        const int dpi = window ? window->GetDPI() : 72;
        const QString text = wrapped(captionActor_->GetTextProperty(), caption_, width - 2 * kMargin, dpi);
        captionActor_->SetInput(text.toUtf8().constData());
        const QSize size = textSize(captionActor_->GetTextProperty(), text, dpi);
        // The band keeps room for kCaptionLines lines whatever the text: a caption that changes
        // (a drag's, a component's) must not resize the mesh's viewport, or the mesh jumps under
        // the cursor. A longer caption widens it.
        const int lineHeight = textSize(captionActor_->GetTextProperty(), QStringLiteral("Ag"), dpi).height();
        const int band = std::max(size.height(), kCaptionLines * lineHeight);
        captionHeight = band + 2 * kMargin;
        captionActor_->SetPosition(kMargin, height - kMargin);
        captionRect_ = QRect(kMargin, kMargin, size.width(), size.height());
        mesh[3] = std::max(0.2, 1.0 - static_cast<double>(captionHeight) / height);
    }
    if (legendVisible()) {
        // The column: the widest of the title's words and the labels, beside the bar.
        vtkTextProperty* labels = bar_->GetLabelTextProperty();
        int labelWidth = 0;
        for (const char* sample : {"-8.88e-05", "0.0698", "less"}) labelWidth = std::max(labelWidth, textSize(labels, QString::fromLatin1(sample)).width());
        for (const QString& entry : entries_) labelWidth = std::max(labelWidth, textSize(bar_->GetAnnotationTextProperty(), entry).width() + kMargin);
        int column = labelWidth + kBarPixels + kMargin;
        for (const QString& word : title_.split(QLatin1Char(' '), Qt::SkipEmptyParts))
            column = std::max(column, textSize(bar_->GetTitleTextProperty(), word).width() + 4);
        const QString title = wrapped(bar_->GetTitleTextProperty(), title_, column);
        bar_->SetTitle(title.toUtf8().constData());
        const int titleHeight = textSize(bar_->GetTitleTextProperty(), title).height() + kTitleGap;
        const int top = height - captionHeight - kMargin;
        const int barHeight = std::max(60, height * kLegendHeightShare / 100 - captionHeight);
        const int x = width - kMargin - column;
        const int y = std::max(kMargin, top - barHeight - titleHeight);
        bar_->SetPosition(x, y);
        bar_->SetPosition2(x + column, top);  // display coordinates: the opposite corner
        bar_->SetBarRatio(static_cast<double>(kBarPixels) / column);
        bar_->SetMaximumWidthInPixels(column);
        legendRect_ = QRect(x, height - top, column, top - y);
        mesh[2] = std::max(0.2, static_cast<double>(x - kMargin) / width);
    }
    return mesh;
}

QRect ViewAnnotations::legendRect() const { return legendRect_; }
QRect ViewAnnotations::captionRect() const { return captionRect_; }

}  // namespace studio
