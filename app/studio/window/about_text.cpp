#include "window/about_text.h"

#include <Eigen/Core>
#include <QCoreApplication>
#include <vtkVersion.h>

namespace studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("AboutText", text); }

struct Entry {
    const char* name;
    const char* licence;
};

// As in data/README.md and each folder's SOURCE.md.
constexpr Entry kData[] = {
    {"dembones-bone", "BSD-3-Clause, &copy; 2025 Electronic Arts (Dem Bones), LICENSE.md beside it"},
    {"ict-facehead", "MIT, &copy; 2020 USC Institute for Creative Technologies (ICT FaceKit), LICENSE beside it"},
    {"splocs-cyl5k", "test data of this project; the reference SPLOCS tool is MIT, &copy; 2013 Thomas Neumann"},
    {"sted", "test data of this project"},
    {"creature-noisy", "made by this project"},
    {"cloth-figure", "made by this project"},
    {"creature-slivers", "made by this project"},
    {"dg-features", "derived from dembones-bone (BSD-3-Clause)"},
    {"captured-jump", "a captured jump whose licence is not known: for measurement and tests only, not shipped"},
};

}  // namespace

QStringList aboutDataFolders() {
    QStringList folders;
    for (const Entry& e : kData) folders << QString::fromLatin1(e.name);
    return folders;
}

QString aboutText() {
    QString text = tr("<h3>SparseDG Studio %1</h3>"
                      "<p>Sparse localized deformation components of mesh animations.</p>")
                       .arg(QStringLiteral(SPARSEDG_VERSION));
    const QString eigen = QStringLiteral("%1.%2.%3").arg(EIGEN_WORLD_VERSION).arg(EIGEN_MAJOR_VERSION).arg(EIGEN_MINOR_VERSION);
    text += tr("<p><b>Libraries</b></p><ul>"
               "<li>Qt %1 (LGPL-3.0; Qt Charts GPL-3.0)</li>"
               "<li>VTK %2 (BSD-3-Clause)</li>"
               "<li>Eigen %3 (MPL-2.0)</li>"
               "<li>OpenMesh (BSD-3-Clause)</li>"
               "<li>HDF5 (BSD-3-Clause-style HDF5 licence)</li>"
               "<li>Assimp (BSD-3-Clause)</li>"
               "<li>tinygltf (MIT)</li></ul>")
                .arg(QString::fromLatin1(qVersion()), QString::fromLatin1(vtkVersion::GetVTKVersion()), eigen);
    text += tr("<p><b>Bundled data</b></p><ul>"
               "<li>The example (resources/example): 40 frames of the Dem Bones \"Bone\" animation, "
               "BSD-3-Clause, &copy; 2025 Electronic Arts, LICENSE.md beside it</li>");
    for (const Entry& e : kData)
        text += QStringLiteral("<li>data/%1: %2</li>").arg(QString::fromLatin1(e.name), QString::fromUtf8(e.licence));
    text += tr("</ul><p>Origin, conversion and licence of each data set: its SOURCE.md "
               "(data/README.md lists them).</p>");
    return text;
}

}  // namespace studio
