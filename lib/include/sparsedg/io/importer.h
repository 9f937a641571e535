#pragma once
// Reading mesh animations: one registry of importers, which the CLI, the studio's file dialogs
// and its drag and drop all ask (cf. f3d's readers, libigl's read_triangle_mesh). An importer
// turns a path into a MeshSequence; the registry picks the importer for a path (by extension,
// then by content), lists the extensions and builds the file-dialog filter.
//
// Built in, in this order (the registry's constructor, in lib/src/io/built_in_importers.cpp):
//   frameFolderImporter()      a folder of OBJ/OFF/PLY frames (io/frame_folder_importer.h)
//   splocsAnimationImporter()  the reference SPLOCS tool's .h5 animation (io/splocs_files.h)
//   assimpImporter()           FBX, glTF 2.0 and Collada scenes through Assimp (io/assimp_importer.h)
// Adding a format is one registration: an importer in its own file (and, for a third-party
// dependency such as Assimp, its own CMake target whose objects join the library) and one line
// in that constructor; or, at run time, ImporterRegistry::global().add(...) before any load.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"

namespace sdg {

// What to read from a file, for the importers that need to be told (the CLI's --fps, --mesh and
// --animation). The defaults read any file that has only one answer.
struct ImportOptions {
    // Frames per second to sample a scene's animation at (0: the file's own rate). For frames
    // without a rate of their own (a folder, an .h5 file) it is the rate they are played at.
    double framesPerSecond = 0.0;
    std::string mesh;       // the animated mesh (node name) of a scene with several
    std::string animation;  // the animation of a scene with several
};

// A scene file that has several animated meshes or animations, and no choice in the options:
// the message lists the choices, `choices` holds them for a chooser.
class ImportChoiceError : public InputError {
public:
    enum class Element { Mesh, Animation };
    ImportChoiceError(const std::string& file, Element element, std::vector<std::string> choices, const std::string& message)
        : InputError(file, 0, message), element(element), choices(std::move(choices)) {}
    Element element;
    std::vector<std::string> choices;
};

struct Importer {
    std::string name;                     // for file dialogs and messages: "OBJ, OFF or PLY frames"
    std::vector<std::string> extensions;  // lower case, with the dot: ".obj"
    // A folder reader: its input is a folder of files with these extensions (one frame each),
    // and a single such file stands for the folder it is in (the sequence it belongs to).
    bool readsFolders = false;
    // Whether ImportOptions::mesh and ::animation mean something to it (scene files); the
    // registry refuses them for the others rather than ignore them.
    bool readsScenes = false;
    // Whether it reads `path`: a file with one of its extensions (or, for a folder reader, a
    // folder), by content where the extension is shared with other formats (".h5").
    std::function<bool(const std::string& path)> canRead;
    // Reads the sequence. Throws InputError naming the file, Cancelled when progress says stop.
    std::function<MeshSequence(const std::string& path, const ImportOptions& options, const ProgressCallback& progress)> read;
};

class ImporterRegistry {
public:
    ImporterRegistry();  // the built-in importers
    // The registry loadSequence() and the applications use.
    static ImporterRegistry& global();

    // Appends an importer; earlier ones are asked first. Not thread-safe: register at start-up.
    void add(Importer importer);
    const std::vector<Importer>& importers() const { return importers_; }

    // The importer that reads `path` (a folder, or a file by extension and content), if any.
    std::optional<Importer> find(const std::string& path) const;
    // Whether some importer lists the extension of `path`: the cheap test of drag and drop.
    bool hasExtension(const std::string& path) const;
    // What `path` loads as: the folder for a frame file of a folder reader, else `path` itself.
    std::string sequencePath(const std::string& path) const;
    // A folder of frames or any file an importer takes. Throws InputError naming the path and
    // the supported extensions when no importer does. The sequence's frame rate is
    // options.framesPerSecond where the input has none; a mesh or animation name given for a
    // folder or another importer that does not read scenes is a ParameterError.
    MeshSequence loadSequence(const std::string& path, const ProgressCallback& progress = {},
                              const ImportOptions& options = {}) const;

    // Every importer's extensions, in registration order, each once.
    std::vector<std::string> supportedExtensions() const;
    // Filter for file dialogs, "All (*.obj *.off ...);;OBJ, OFF or PLY frames (*.obj ...);;...":
    // first `allLabel` with every extension, then one entry per importer (Qt's filter syntax).
    std::string fileDialogFilter(const std::string& allLabel) const;

private:
    std::vector<Importer> importers_;
};

// ImporterRegistry::global().loadSequence(path, progress, options).
MeshSequence loadSequence(const std::string& path, const ProgressCallback& progress = {}, const ImportOptions& options = {});

// "ext" of "a/b.EXT" in lower case with the dot (".ext"); empty without one.
std::string lowerCaseExtension(const std::string& path);

}  // namespace sdg
