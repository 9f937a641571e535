#include "view/material_palette.h"

#include <QHash>
#include <QRegularExpression>
#include <QString>
#include <QStringList>
#include <algorithm>
#include <iterator>

namespace studio {

namespace {

// Tableau 10: hues told apart at a glance.
const QColor kPalette[] = {QColor(78, 121, 167), QColor(242, 142, 43), QColor(225, 87, 89), QColor(118, 183, 178),
                           QColor(89, 161, 79),  QColor(237, 201, 72), QColor(176, 122, 161), QColor(255, 157, 167),
                           QColor(156, 117, 95), QColor(186, 176, 172)};

// newmtl NAME ... Kd r g b, from every library's text (a later definition of a name wins).
QHash<QString, QColor> diffuseColours(const sdg::Surface& surface) {
    QHash<QString, QColor> kd;
    for (const sdg::MaterialLibrary& library : surface.materialLibraries) {
        QString current;
        for (const QString& raw : QString::fromStdString(library.text).split(QLatin1Char('\n'))) {
            const QStringList t = raw.trimmed().split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
            if (t.isEmpty()) continue;
            if (t[0] == QLatin1String("newmtl")) current = t.mid(1).join(QLatin1Char(' '));
            if (t[0] != QLatin1String("Kd") || t.size() < 4 || current.isEmpty()) continue;
            bool ok[3];
            const double c[3] = {t[1].toDouble(&ok[0]), t[2].toDouble(&ok[1]), t[3].toDouble(&ok[2])};
            if (ok[0] && ok[1] && ok[2])
                kd[current] = QColor::fromRgbF(static_cast<float>(std::clamp(c[0], 0.0, 1.0)), static_cast<float>(std::clamp(c[1], 0.0, 1.0)),
                                               static_cast<float>(std::clamp(c[2], 0.0, 1.0)));
        }
    }
    return kd;
}

}  // namespace

MaterialColours materialColours(const sdg::Surface& surface) {
    const QHash<QString, QColor> kd = diffuseColours(surface);
    MaterialColours m;
    int next = 0;  // palette colours go to the groups without Kd, in order
    for (const std::string& name : surface.materials) {
        const auto it = kd.find(QString::fromStdString(name));
        m.fromKd << (it != kd.end());
        m.colours << (it != kd.end() ? *it : kPalette[next++ % std::size(kPalette)]);
    }
    return m;
}

}  // namespace studio
