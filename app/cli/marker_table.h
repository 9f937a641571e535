#pragma once
// `sparsedg evaluate --markers`: its options, its part of --help, and the marker rows of the
// printed table and of the CSV (pipeline/held_out_markers.h, evaluation/marker_fit.h).
#include <set>
#include <string>

#include "arguments.h"
#include "sparsedg/pipeline/held_out_evaluation.h"

namespace sdg::cli {

std::set<std::string> markerOptionNames();
const char* markerOptionsHelp();
// The marker settings of the command line, without the marker file's vertices (readMarkerVertices
// reads them once the input's vertex count is known). Throws ParameterError for a bad value, a
// marker option without --markers or --marker-file, or both of those.
HeldOutMarkers parseMarkerOptions(const Arguments& args);
void readMarkerVertices(const Arguments& args, int vertexCount, HeldOutMarkers& markers);

// What the marker lines under each row say (printed once, before the table).
std::string markerLegend(const HeldOutMarkers& markers);
// The lines printed under an evaluation row: one per marker set.
std::string markerLines(const EvaluationRow& row);
// The CSV columns: the header's part (",markers,..."), the empty fields of a row without
// markers, and the rows of `row`'s marker sets: "method,K," then `blanks` empty fields, then
// the marker columns.
std::string markerCsvHeader();
std::string markerCsvBlanks();
std::string markerCsvRows(const EvaluationRow& row, int blanks);

}  // namespace sdg::cli
