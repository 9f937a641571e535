#pragma once
// The sub-commands of `sparsedg`; each returns the process exit code.
#include <map>
#include <Eigen/Core>
#include <set>
#include <string>

#include "arguments.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/core/mesh.h"
#include "sparsedg/core/progress.h"
#include "sparsedg/io/importer.h"

namespace sdg::cli {

int runDecompose(int argc, char** argv);
int runReconstruct(int argc, char** argv);
int runEvaluate(int argc, char** argv);
int runInfo(int argc, char** argv);
int runExport(int argc, char** argv);
int runBench(int argc, char** argv);
int runConvert(int argc, char** argv);
int runFit(int argc, char** argv);
// (The arguments that reconstruct, fit and export share: result_arguments.h.)

// The settings options shared by decompose and evaluate, from the settings table
// (decompose/settings_schema.h): its flags and presets, its options taking a value, its short aliases.
std::set<std::string> settingsFlags();
std::set<std::string> settingsOptions();
std::map<std::string, std::string> settingsAliases();
// The settings the command line asks for; the options in `handledByCommand` are left to the
// command (evaluate reads --method and -K as lists).
DecompositionSettings parseSettings(const Arguments& args, const std::set<std::string>& handledByCommand = {});
// The settings part of `--help`, by group, with every default, without `handledByCommand`.
std::string settingsHelp(const std::set<std::string>& handledByCommand = {});

// The import options of the commands that read an input animation (import_options.cpp):
// --fps, --mesh, --animation; what they ask for; their part of `--help`.
std::set<std::string> importOptionNames();
ImportOptions parseImportOptions(const Arguments& args);
const char* importOptionsHelp();

// `info INPUT`'s noise floor lines (noise_summary.cpp).
void printNoiseSummary(const MeshSequence& sequence);

}  // namespace sdg::cli
