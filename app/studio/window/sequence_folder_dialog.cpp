#include "window/sequence_folder_dialog.h"

#include <QFileDialog>
#include <QStringList>

namespace studio {

void configureSequenceFolderDialog(QFileDialog& dialog) {
    dialog.setOption(QFileDialog::DontUseNativeDialog, true);
    dialog.setFileMode(QFileDialog::Directory);
    dialog.setOption(QFileDialog::ShowDirsOnly, false);
    dialog.setAcceptMode(QFileDialog::AcceptOpen);
    // The loader takes these extensions in any case; the filter is matched as written.
    dialog.setNameFilters({QFileDialog::tr("Mesh frames (*.obj *.off *.ply *.OBJ *.OFF *.PLY)"),
                           QFileDialog::tr("All files (*)")});
    dialog.setLabelText(QFileDialog::Accept, QFileDialog::tr("Open Folder"));
}

}  // namespace studio
