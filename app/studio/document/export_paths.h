#pragma once
// Where the export and save dialogs start: next to the input with a name from it and from what
// is exported (`walk-pose.obj`, `skin-components.glb`), or in the folder last used for an
// export of this input. An input folder of frames is never the place (an OBJ written there
// would be read as one more frame next time): its parent is.
#include <QString>

namespace studio {

class ExportPaths {
public:
    // `input`: the open sequence's folder or file, else the result file; empty: nothing open.
    void setInput(const QString& input);
    QString input() const { return input_; }

    // The folder the dialogs start in: the last one used for this input, else the input's.
    QString startFolder() const;
    // startFolder()/<input stem>-<what><extension> ("pose", ".obj"); `what` alone without input.
    QString suggestedFile(const QString& what, const QString& extension) const;
    // The user chose `path` (a file, or a folder to export into): the next dialog starts where
    // it lies.
    void used(const QString& path);

private:
    QString input_;
    QString lastFolder_;
};

}  // namespace studio
