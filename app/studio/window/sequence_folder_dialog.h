#pragma once
// The dialog behind File > Open Sequence Folder. It chooses a folder but also lists the mesh
// frames inside the folder it shows, so that a user can see which folder holds frames.
class QFileDialog;

namespace studio {

// Directory mode, files shown (ShowDirsOnly off) and filtered to .obj/.off/.ply, and Qt's own
// dialog: native folder pickers (GTK, Windows) list folders only, whatever the options say.
void configureSequenceFolderDialog(QFileDialog& dialog);

}  // namespace studio
