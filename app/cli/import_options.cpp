// The import options of every command that reads an input animation (decompose, evaluate,
// convert, info): how to read a scene file (io/importer.h: ImportOptions). They say how to READ
// the input, not how to decompose it, so they are not decomposition settings.
#include "commands.h"
#include "sparsedg/core/errors.h"

namespace sdg::cli {

std::set<std::string> importOptionNames() { return {"--fps", "--mesh", "--animation"}; }

ImportOptions parseImportOptions(const Arguments& args) {
    ImportOptions options;
    if (args.has("--fps")) {
        options.framesPerSecond = args.number("--fps", 0.0);
        if (!(options.framesPerSecond > 0)) throw ParameterError("--fps must be positive, got " + args.text("--fps"));
    }
    options.mesh = args.text("--mesh");
    options.animation = args.text("--animation");
    if (args.has("--mesh") && options.mesh.empty()) throw ParameterError("--mesh needs a name");
    if (args.has("--animation") && options.animation.empty()) throw ParameterError("--animation needs a name");
    return options;
}

const char* importOptionsHelp() {
    return "\nInput (a folder of OBJ/OFF/PLY frames, a reference SPLOCS .h5, or an FBX, glTF 2.0 (.gltf,\n"
           ".glb) or Collada (.dae) scene with an animated mesh, read through Assimp):\n"
           "  --fps N                  frames per second to sample a scene's animation at (default: the\n"
           "                           file's rate, FBX, or the rate of its key times, glTF and Collada);\n"
           "                           for frames without a rate (folders, .h5), the rate they play at\n"
           "  --mesh NAME              the animated mesh (scene node) to read when there are several\n"
           "  --animation NAME         the animation to read when there are several\n"
           "A scene's mesh comes merged (pieces per material) and welded at UV/normal seams, in the\n"
           "scene's units after the format's unit scale (FBX: metres) and Assimp's Y-up axes.\n";
}

}  // namespace sdg::cli
