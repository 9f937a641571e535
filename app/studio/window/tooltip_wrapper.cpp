#include "window/tooltip_wrapper.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QHelpEvent>
#include <QStringList>
#include <QTextDocument>
#include <QToolTip>
#include <QWidget>

namespace studio {

QString wrapToolTip(const QString& text, int width) {
    if (text.isEmpty() || Qt::mightBeRichText(text)) return text;
    QStringList lines;
    for (const QString& paragraph : text.split(QLatin1Char('\n'))) {
        QString line;
        for (const QString& word : paragraph.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
            if (!line.isEmpty() && line.size() + 1 + word.size() > width) {
                lines << line;
                line.clear();
            }
            line += (line.isEmpty() ? QString() : QStringLiteral(" ")) + word;
        }
        lines << line;
    }
    return lines.join(QLatin1Char('\n'));
}

void ToolTipWrapper::install() {
    if (qApp->findChild<ToolTipWrapper*>(QString(), Qt::FindDirectChildrenOnly)) return;
    qApp->installEventFilter(new ToolTipWrapper(qApp));
}

bool ToolTipWrapper::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::ToolTip) return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget) return false;
    const auto* help = static_cast<QHelpEvent*>(event);
    QString text = widget->toolTip();
    // An item view's cells: the tooltip comes from the model, asked for on the viewport.
    if (auto* view = qobject_cast<QAbstractItemView*>(widget->parentWidget()); view && view->viewport() == widget)
        text = view->indexAt(help->pos()).data(Qt::ToolTipRole).toString();
    const QString wrapped = wrapToolTip(text);
    if (wrapped == text) return false;  // short, rich or none: Qt shows it as it is
    QToolTip::showText(help->globalPos(), wrapped, widget);
    return true;
}

}  // namespace studio
