#pragma once
// Command line of sparsedg-studio:
//   sparsedg-studio [FOLDER|RESULT.h5]          opens that (default: the bundled example)
//   --no-example                                starts empty
//   --screenshot-dir DIR                        opens the example (or FOLDER), decomposes with a
//                                               small K, writes DIR/<view-mode>.png per view mode, quits
//   --benchmark-slider FOLDER                   decomposes FOLDER with a small K, drags a weight
//                                               slider through the real widgets and prints the update rate
//   --no-restore                                never offers to restore a session left by a crash
//                                               (scripted runs; the session is left untouched)
//   --restore                                   restores such a session without asking (tests, scripting)
//   --set-weights K=W,...                       sets edited weights once the result is open (tests, scripting)
#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>

namespace studio {

struct StartupOptions {
    QString open;               // folder or result file; empty = the bundled example
    bool noExample = false;
    QString screenshotDir;
    QString benchmarkFolder;
    int components = 8;         // K for --screenshot-dir and --benchmark-slider
    int iterations = 5;         // iterations for the same
    int benchmarkSteps = 300;   // slider positions visited
    QString method = QStringLiteral("dg");
    enum class Restore { Ask, Accept, Skip } restore = Restore::Ask;
    QList<QPair<int, double>> setWeights;  // component (0-based), weight
};

// Parses the arguments (the first is the program). On error or --help/--version, returns false
// with the text to print in `message` (and `exitCode`).
bool parseStartupOptions(const QStringList& arguments, StartupOptions& options, QString& message, int& exitCode);

}  // namespace studio

namespace studio {

// Organisation, application name, version and desktop file name (QSettings uses the first two).
void setApplicationIdentity();

}  // namespace studio
