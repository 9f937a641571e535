#pragma once
// What Help > About says: the version (the CMake project's), the libraries the studio is built on
// with their licences, and the licences of the bundled data (resources/example and data/*, whose
// SOURCE.md files give the details). Rich text for the About dialog.
#include <QString>
#include <QStringList>

namespace studio {

QString aboutText();
// The folders of data/ the text names (a GUI test checks that each data/*/SOURCE.md is among them).
QStringList aboutDataFolders();

}  // namespace studio
