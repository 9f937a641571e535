// The decomposition settings on the command line: every option, alias, default and help line
// comes from the settings table (decompose/settings_schema.h).
#include "commands.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/decompose/settings_schema.h"

namespace sdg::cli {

namespace {

constexpr size_t kHelpWidth = 100;
constexpr size_t kOptionColumn = 27;  // where the help text starts

// `text` wrapped to kHelpWidth, every line after the first indented to kOptionColumn. A '\1'
// is a space that does not break.
std::string wrapped(const std::string& text, size_t column) {
    std::string out, word;
    bool first = true;
    auto flush = [&] {
        if (word.empty()) return;
        if (!first && column + 1 + word.size() > kHelpWidth) {
            out += "\n" + std::string(kOptionColumn, ' ');
            column = kOptionColumn;
        } else if (!first) {
            out += ' ';
            ++column;
        }
        out += word;
        column += word.size();
        word.clear();
        first = false;
    };
    for (char c : text) {
        if (c == ' ') flush();
        else word += c == '\1' ? ' ' : c;
    }
    flush();
    return out;
}

// "  --option VALUE" padded to the help column, then the wrapped help.
std::string helpLine(const std::string& synopsis, const std::string& help) {
    std::string line = "  " + synopsis;
    if (line.size() + 2 > kOptionColumn) line += "  ";
    else line.resize(kOptionColumn, ' ');
    return line + wrapped(help, line.size()) + "\n";
}

std::string synopsisOf(const Setting& s) {
    std::string text = s.shortOption ? std::string(s.shortOption) + ", " + s.option : std::string(s.option);
    if (s.flagValue) return text;
    if (s.metavar) return text + " " + s.metavar;
    std::string names;
    for (const ChoiceName& c : *s.choices)
        if (c.label) names += (names.empty() ? "" : "|") + std::string(c.name);
    return text + " " + names;
}

}  // namespace

std::set<std::string> settingsFlags() {
    std::set<std::string> flags;
    for (const Setting& s : settingsSchema())
        if (s.option && s.flagValue) flags.insert(s.option);
    for (const SettingsPreset& p : settingsPresets()) flags.insert(p.option);
    return flags;
}

std::set<std::string> settingsOptions() {
    std::set<std::string> options;
    for (const Setting& s : settingsSchema())
        if (s.option && !s.flagValue) options.insert(s.option);
    return options;
}

std::map<std::string, std::string> settingsAliases() {
    std::map<std::string, std::string> aliases;
    for (const Setting& s : settingsSchema())
        if (s.option && s.shortOption) aliases[s.shortOption] = s.option;
    return aliases;
}

DecompositionSettings parseSettings(const Arguments& args, const std::set<std::string>& handledByCommand) {
    std::map<std::string, std::string> given = args.values();
    for (const std::string& option : handledByCommand) given.erase(option);
    const DecompositionSettings s = settingsFromOptions(given);
    if (s.solver.compat && s.align) throw ParameterError("--compat and --align exclude each other: compat mode expects aligned data");
    return s;
}

std::string settingsHelp(const std::set<std::string>& handledByCommand) {
    std::string help;
    for (SettingGroup group : {SettingGroup::Main, SettingGroup::BeyondThePaper, SettingGroup::SolverDetails}) {
        std::string lines;
        for (const Setting& s : settingsSchema()) {
            if (s.group != group || !s.option || handledByCommand.count(s.option)) continue;
            std::string text = s.help;
            if (!s.flagValue) {
                std::string fallback = "(default " + s.defaultText() + ")";
                for (char& c : fallback)
                    if (c == ' ') c = '\1';
                text += " " + fallback;
            }
            lines += helpLine(synopsisOf(s), text);
        }
        if (lines.empty()) continue;
        help += *groupTitle(group) ? std::string("\n") + groupTitle(group) + ":\n" : std::string("\n");
        help += lines;
    }
    help += "\nPresets, applied before the options above (which still override single choices):\n";
    for (const SettingsPreset& p : settingsPresets())
        if (p.help) help += helpLine(p.option, p.help);  // else documented by its setting's flag
    return help;
}

}  // namespace sdg::cli
