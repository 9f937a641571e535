#pragma once
// The sub-commands of `sparsedg`; each returns the process exit code.
#include <set>
#include <string>

#include "arguments.h"
#include "sparsedg/model/decomposition.h"
#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"

namespace sdg::cli {

int runDecompose(int argc, char** argv);
int runReconstruct(int argc, char** argv);
int runEvaluate(int argc, char** argv);
int runInfo(int argc, char** argv);
int runExport(int argc, char** argv);
int runBench(int argc, char** argv);
int runConvert(int argc, char** argv);

// Options shared by decompose and evaluate (solver and pre-processing); method and K are
// read by each command (single values for decompose, lists for evaluate).
std::set<std::string> settingsFlags();
std::set<std::string> settingsOptions();
DecompositionSettings parseSettings(const Arguments& args);

// A folder of frames, or a reference SPLOCS animation file (.h5).
MeshSequence loadInput(const std::string& path, const ProgressCallback& progress);

}  // namespace sdg::cli
