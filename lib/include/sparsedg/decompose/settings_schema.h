#pragma once
// One table of every decomposition setting (DecompositionSettings and its SplocsParams): per
// setting its names in every place it appears (QSettings key, studio widget, HDF5 attribute, CLI
// option), its type, range, default, label, group, help and string form. The CLI (parsing and
// --help), the studio's settings dock (widgets and persistence), the result file, `sparsedg info`
// and parameter equality all iterate it: a new setting is one row of the table in
// settings_schema.cpp, plus the struct field it sets.
#include <map>
#include <string>
#include <vector>

#include "sparsedg/decompose/decomposition.h"

namespace sdg {

// ---------------------------------------------------------------------------------------------
// Enumerations and their names: one table per enum.

// One value of an enum: `name` is how it is typed and stored (CLI, QSettings, HDF5 attribute),
// `label` how the studio shows it. An entry without a label is an alias that is accepted but
// never written (the canonical name is the first entry of that value).
struct ChoiceName {
    int value;
    const char* name;
    const char* label;
};

// The names of Method, Toggle, RigidMotionFit, StretchRepresentation, LambdaScaling, LambdaChoice,
// WeightConstraint and ComponentSolver (specialised in settings_schema.cpp; any other Enum does not link).
template <typename Enum>
const std::vector<ChoiceName>& choiceNames();

// The canonical name of `value` in `names`.
const char* choiceName(const std::vector<ChoiceName>& names, int value);
// The value called `name` (aliases included); ParameterError naming `option` and the valid
// names otherwise.
int choiceValue(const std::vector<ChoiceName>& names, const std::string& name, const std::string& option);

template <typename Enum>
const char* enumName(Enum value) {
    return choiceName(choiceNames<Enum>(), static_cast<int>(value));
}
template <typename Enum>
Enum parseEnum(const std::string& name, const std::string& option) {
    return static_cast<Enum>(choiceValue(choiceNames<Enum>(), name, option));
}

// ---------------------------------------------------------------------------------------------
// The settings table.

enum class SettingType {
    Integer,  // HDF5 int32
    Real,     // HDF5 float64; string form: the shortest text that reads back to the same double
    Boolean,  // HDF5 int32 0/1; string form "true" / "false"
    Choice,   // an enum; HDF5 fixed-length string; string form: its name
};

// How the studio and `--help` group the settings, in this order.
enum class SettingGroup { Main, BeyondThePaper, SolverDetails };
const char* groupTitle(SettingGroup group);  // "" (Main), "Beyond the paper", "Solver details"

struct Setting {
    // camelCase; QSettings key "decomposition/<id>", studio widget objectName "<id>Box".
    const char* id = nullptr;
    SettingType type = SettingType::Real;
    // HDF5 root attribute of the result file; nullptr: not a parameter of the result (not stored,
    // not compared).
    const char* attribute = nullptr;
    const char* legacyAttribute = nullptr;  // also written under this name, for older readers
    // The string form that files without the attribute meant (those written before the setting
    // existed); nullptr: the attribute is required.
    const char* valueInOlderFiles = nullptr;
    // Command line: the long option (nullptr: none), its short alias, and for a flag the string
    // form it sets (nullptr: the option takes a value, called `metavar` in --help).
    const char* option = nullptr;
    const char* shortOption = nullptr;
    const char* flagValue = nullptr;
    const char* metavar = nullptr;
    // Valid range of Integer and Real settings; `minimumExclusive`: the value must exceed it.
    double minimum = 0;
    double maximum = 0;
    bool minimumExclusive = false;
    const std::vector<ChoiceName>* choices = nullptr;  // Choice: its enum's names, in display order
    // What people read: its label (studio, `sparsedg info`) and group; whether the studio shows
    // (and persists) it, and how its spin box looks: `guiMaximum` bounds it where `maximum` is
    // unbounded; the minimum is shown as `specialValueText` when set.
    const char* label = nullptr;
    SettingGroup group = SettingGroup::Main;
    bool inStudio = true;
    double guiMaximum = 0;
    int decimals = 0;
    double step = 1;
    const char* suffix = nullptr;
    const char* specialValueText = nullptr;
    const char* help = nullptr;  // --help text and the studio's tooltip
    // A word the setting takes instead of a value, and what it sets then (nullptr: none):
    // `--lambda auto` is --lambda-choice validation. get() never writes it.
    const char* word = nullptr;
    void (*applyWord)(DecompositionSettings&) = nullptr;
    // The field: numbers as they are, booleans as 0/1, enums as their int value.
    double (*read)(const DecompositionSettings&) = nullptr;
    void (*write)(DecompositionSettings&, double) = nullptr;

    bool isResultParameter() const { return attribute != nullptr; }
    // The name errors use: the CLI option, else the id.
    std::string name() const { return option ? option : id; }

    // The string form (CLI value, QSettings value, HDF5 string attribute).
    std::string get(const DecompositionSettings& settings) const;
    std::string defaultText() const { return get(DecompositionSettings()); }
    // Parses and validates `text` (or applies `word`); ParameterError naming `context` (default:
    // name()) otherwise.
    void set(DecompositionSettings& settings, const std::string& text, const std::string& context = {}) const;
    double value(const DecompositionSettings& settings) const { return read(settings); }
    // Validates (range, whole number, known enum value; booleans take any number, non-zero = true).
    void setValue(DecompositionSettings& settings, double value, const std::string& context = {}) const;
    bool same(const DecompositionSettings& a, const DecompositionSettings& b) const { return read(a) == read(b); }
};

// Every setting, in display order (by group, then as listed).
const std::vector<Setting>& settingsSchema();
// The setting called `id`; throws ParameterError when there is none.
const Setting& settingById(const std::string& id);

// Options that set several settings at once (--paper, --compat). They are applied before every
// explicit option, so that explicit options still override single choices. A preset whose option
// is also a setting's flag (--compat) is documented by that setting (help is nullptr).
struct SettingsPreset {
    const char* option;
    const char* help;
    void (*apply)(DecompositionSettings&);
};
const std::vector<SettingsPreset>& settingsPresets();

// The settings a command line asks for: `given` maps long options to their values (flags to
// anything). Defaults, then the presets given, then every setting's option given, in table
// order. Entries that are not settings' options are ignored. Throws ParameterError naming the option.
DecompositionSettings settingsFromOptions(const std::map<std::string, std::string>& given);

// Equality of every parameter of the result (every setting but threads; lambda not either when
// both choose it by validation).
bool sameResultParameters(const DecompositionSettings& a, const DecompositionSettings& b);

}  // namespace sdg
