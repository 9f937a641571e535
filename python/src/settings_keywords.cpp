#include "settings_keywords.h"

#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "sparsedg/core/errors.h"
#include "sparsedg/solver/splocs_params.h"

namespace sdg::python {

std::string keywordOf(const std::string& option) {
    std::string keyword = option.substr(option.find_first_not_of('-'));
    for (char& c : keyword)
        if (c == '-') c = '_';
    return keyword;
}

namespace {

// One keyword of the table: a setting (setting != nullptr) or a preset.
struct Keyword {
    std::string name;  // canonical
    const Setting* setting = nullptr;
    const SettingsPreset* preset = nullptr;
    std::string option() const { return setting ? setting->option : preset->option; }
};

bool isPythonKeyword(const std::string& name) {
    return py::module_::import("keyword").attr("iskeyword")(name).cast<bool>();
}

// Every keyword and alias -> its entry; `order` lists the canonical names in table order.
struct KeywordTable {
    std::map<std::string, Keyword> byName;
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::string>> aliases;  // canonical -> aliases
};

const KeywordTable& keywordTable() {
    static const KeywordTable table = [] {
        KeywordTable t;
        auto add = [&t](Keyword k) {
            const std::string name = k.name;
            t.byName[name] = k;
            t.order.push_back(name);
            if (isPythonKeyword(name)) {
                t.byName[name + "_"] = k;
                t.aliases[name].push_back(name + "_");
            }
        };
        for (const Setting& s : settingsSchema()) {
            if (!s.option) continue;
            Keyword k{keywordOf(s.option), &s, nullptr};
            add(k);
            if (s.shortOption) {
                const std::string alias = keywordOf(s.shortOption);
                t.byName[alias] = k;
                t.aliases[k.name].push_back(alias);
            }
        }
        for (const SettingsPreset& p : settingsPresets()) {
            const std::string name = keywordOf(p.option);
            if (t.byName.count(name)) continue;  // --compat: a setting's flag that is also a preset
            add({name, nullptr, &p});
        }
        return t;
    }();
    return table;
}

std::string typeName(py::handle value) { return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>(); }

bool isBoolean(py::handle value) {
    return py::isinstance<py::bool_>(value) || typeName(value) == "bool_";  // Python's or NumPy's
}

// The CLI's text for `value` of setting `s`; ValueError naming `keyword` when the type is wrong.
std::string textOf(const Setting& s, py::handle value, const std::string& keyword) {
    const auto wrong = [&](const char* expected) {
        return py::value_error(keyword + " expects " + expected + ", got " + typeName(value) + " " +
                               py::repr(value).cast<std::string>());
    };
    // The setting's word, as the CLI takes it (lambda_="auto" is --lambda auto).
    if (s.word && py::isinstance<py::str>(value) && value.cast<std::string>() == s.word) return s.word;
    switch (s.type) {
        case SettingType::Boolean:
            if (!isBoolean(value)) throw wrong("True or False");
            return PyObject_IsTrue(value.ptr()) ? "true" : "false";
        case SettingType::Integer:
            if (isBoolean(value) || !PyIndex_Check(value.ptr())) throw wrong("a whole number");
            return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
        case SettingType::Real:
            if (isBoolean(value)) throw wrong("a number");
            if (PyIndex_Check(value.ptr())) return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
            if (!PyFloat_Check(value.ptr()) && !py::hasattr(value, "__float__")) throw wrong("a number");
            // repr: the shortest text that reads back to the same double, as the CLI reads it
            return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
        case SettingType::Choice:
            if (!py::isinstance<py::str>(value)) throw wrong("a name (str)");
            return value.cast<std::string>();
    }
    return {};
}

[[noreturn]] void unknownKeyword(const std::string& function, const std::string& name) {
    const KeywordTable& table = keywordTable();
    py::list names;
    for (const auto& entry : table.byName) names.append(entry.first);
    const py::list close = py::module_::import("difflib").attr("get_close_matches")(name, names, 3);
    std::string message = function + "() got an unknown keyword '" + name + "'";
    if (!close.empty()) {
        message += "; did you mean";
        for (size_t i = 0; i < close.size(); ++i) message += (i ? ", '" : " '") + close[i].cast<std::string>() + "'";
        message += "?";
    }
    message += " (settings: ";
    for (size_t i = 0; i < table.order.size(); ++i) message += (i ? ", " : "") + table.order[i];
    throw py::value_error(message + ")");
}

}  // namespace

DecompositionSettings settingsFromKeywords(const py::dict& keywords, const std::string& function,
                                           const std::set<std::string>& handledByCaller) {
    const KeywordTable& table = keywordTable();
    std::map<std::string, std::string> given;  // CLI option -> text, as settingsFromOptions takes them
    std::map<std::string, std::string> givenAs;  // canonical -> the name the caller used
    for (const auto& item : keywords) {
        const std::string name = py::str(item.first).cast<std::string>();
        const auto it = table.byName.find(name);
        if (it == table.byName.end()) unknownKeyword(function, name);
        const Keyword& k = it->second;
        if (handledByCaller.count(k.name)) continue;
        if (givenAs.count(k.name))
            throw py::value_error(function + "() got " + k.name + " twice (as '" + givenAs[k.name] + "' and '" + name + "')");
        givenAs[k.name] = name;
        if (item.second.is_none()) continue;  // the default
        if (k.preset) {
            if (!isBoolean(item.second)) throw py::value_error(name + " expects True or False");
            if (PyObject_IsTrue(item.second.ptr())) given[k.option()] = "1";
            continue;
        }
        const Setting& s = *k.setting;
        const std::string text = textOf(s, item.second, name);
        DecompositionSettings scratch;
        s.set(scratch, text, name);  // checks the value with this keyword in the message
        // A flag (--align, --compat) is given or not: False is its default, as without the flag.
        if (s.flagValue && text == "false") continue;
        given[s.option] = text;
    }
    const DecompositionSettings settings = settingsFromOptions(given);
    // As the CLI's parseSettings (app/cli/settings_options.cpp).
    if (settings.solver.compat && settings.align)
        throw ParameterError("compat and align exclude each other: compat mode expects aligned data");
    return settings;
}

py::dict settingsDict(const DecompositionSettings& settings) {
    py::dict out;
    for (const Setting& s : settingsSchema()) {
        if (!s.option) continue;
        const double v = s.value(settings);
        const std::string key = keywordOf(s.option);
        switch (s.type) {
            case SettingType::Integer: out[key.c_str()] = static_cast<long long>(v); break;
            case SettingType::Real: out[key.c_str()] = v; break;
            case SettingType::Boolean: out[key.c_str()] = v != 0; break;
            case SettingType::Choice: out[key.c_str()] = s.get(settings); break;
        }
    }
    return out;
}

py::list settingsTable() {
    const KeywordTable& table = keywordTable();
    const DecompositionSettings defaults;
    py::list rows;
    for (const std::string& name : table.order) {
        const Keyword& k = table.byName.at(name);
        py::dict row;
        row["keyword"] = name;
        py::list aliases;
        if (table.aliases.count(name))
            for (const std::string& a : table.aliases.at(name)) aliases.append(a);
        row["aliases"] = aliases;
        row["option"] = k.option();
        if (k.preset) {
            row["type"] = "preset";
            row["default"] = false;
            row["help"] = k.preset->help ? k.preset->help : "";
            row["label"] = name;
            row["group"] = "Presets";
            rows.append(row);
            continue;
        }
        const Setting& s = *k.setting;
        static const char* types[] = {"int", "float", "bool", "choice"};
        row["type"] = types[static_cast<int>(s.type)];
        row["default"] = settingsDict(defaults)[name.c_str()];
        py::list choices;
        if (s.choices)
            for (const ChoiceName& c : *s.choices)
                if (c.label) choices.append(py::make_tuple(c.name, c.label));
        row["choices"] = choices;
        if (s.type == SettingType::Integer || s.type == SettingType::Real) {
            row["minimum"] = s.minimum;
            row["minimum_exclusive"] = s.minimumExclusive;
            row["maximum"] = s.maximum;
        }
        row["label"] = s.label ? s.label : name.c_str();
        row["group"] = *groupTitle(s.group) ? groupTitle(s.group) : "Main";
        row["help"] = s.help ? s.help : "";
        rows.append(row);
    }
    return rows;
}

void checkSettings(const DecompositionSettings& settings) {
    validate(settings.solver, std::numeric_limits<int>::max());
}

void bindSettings(py::module_& m) {
    m.def("settings_table", &settingsTable, R"doc(
The settings table: one dict per keyword of decompose() (keyword, aliases, option, type:
int / float / bool / choice / preset, default, choices as (name, label), minimum, maximum,
label, group, help), in the table's order.)doc");

    m.def(
        "check_settings",
        [](const py::kwargs& keywords) {
            const DecompositionSettings settings = settingsFromKeywords(keywords, "check_settings");
            checkSettings(settings);
            return settingsDict(settings);
        },
        R"doc(
check_settings(**settings) -> dict

The settings that decompose() makes of these keywords (every setting, keyword -> value, as
Result.settings), checked as decompose() checks them before it reads its input: each value by
the settings table (range, type, choice) and the values together (d_min < d_max, compat without
the fast component solver, ...). ValueError with decompose()'s message otherwise; K larger than
the mesh's element count is found by decompose() only.)doc");
}

}  // namespace sdg::python
