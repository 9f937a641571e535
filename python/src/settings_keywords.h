#pragma once
// The decomposition settings as Python keywords, all from the settings table
// (decompose/settings_schema.h): a setting's keyword is its CLI option without the dashes, '-' as '_'
// (--dmin: dmin, --global-motion: global_motion); its short option is an alias (-K: K); a keyword
// that Python reserves also takes a trailing '_' (lambda_); the presets are keywords too (paper,
// compat). The values are checked by the table with the keyword named in the message, then the
// settings are made by the CLI's own function, settingsFromOptions: defaults, presets, then each
// setting in table order, so a keyword call and the command line give the same settings.
#include <pybind11/pybind11.h>

#include <set>
#include <string>

#include "sparsedg/decompose/settings_schema.h"

namespace sdg::python {

namespace py = pybind11;

// `keywords` (a dict of keyword -> value; None values mean the default) as settings. ValueError
// naming `function` and the keyword for an unknown keyword or a bad value. Keywords in
// `handledByCaller` (their canonical names) are not settings here and are skipped.
DecompositionSettings settingsFromKeywords(const py::dict& keywords, const std::string& function,
                                           const std::set<std::string>& handledByCaller = {});

// The settings as a dict keyword -> value (int, float, bool or str), in table order.
py::dict settingsDict(const DecompositionSettings& settings);

// The table for Python: a list of dicts (keyword, aliases, option, type, default, choices,
// minimum, maximum, label, group, help), in table order; then the presets (type "preset").
py::list settingsTable();

// The checks of the settings together that a decomposition makes before it reads its input
// (validate(SplocsParams): K >= 1, d_min < d_max, compat without the fast solver, ...), with the
// core's message (ParameterError). The element count is not known here: K > elements is not checked.
void checkSettings(const DecompositionSettings& settings);

// sparsedg.settings_table and sparsedg.check_settings.
void bindSettings(py::module_& m);

// The keyword of a CLI option ("--global-motion" -> "global_motion").
std::string keywordOf(const std::string& option);

}  // namespace sdg::python
