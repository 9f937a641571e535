#include "arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sparsedg/core/errors.h"

namespace sdg::cli {

Arguments::Arguments(int argc, char** argv, int first, const std::set<std::string>& flags,
                     const std::set<std::string>& options, const std::map<std::string, std::string>& aliases) {
    for (int i = first; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.size() > 1 && arg[0] == '-' && !(arg.size() > 1 && (std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.'))) {
            std::string value;
            bool hasValue = false;
            const auto eq = arg.find('=');
            if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
                value = arg.substr(eq + 1);
                arg = arg.substr(0, eq);
                hasValue = true;
            }
            auto alias = aliases.find(arg);
            const std::string name = alias != aliases.end() ? alias->second : arg;
            if (flags.count(name)) {
                if (hasValue) throw ParameterError("option " + arg + " takes no value");
                values_[name] = "1";
            } else if (options.count(name)) {
                if (!hasValue) {
                    if (i + 1 >= argc) throw ParameterError("option " + arg + " needs a value");
                    value = argv[++i];
                }
                values_[name] = value;
            } else {
                throw ParameterError("unknown option " + arg + " (see --help)");
            }
        } else {
            positional_.push_back(arg);
        }
    }
}

std::string Arguments::text(const std::string& name, const std::string& fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
}

int parseInteger(const std::string& option, const std::string& text) {
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno != 0 || v < -2147483647L || v > 2147483647L)
        throw ParameterError(option + " expects a whole number, got '" + text + "'");
    return static_cast<int>(v);
}

double parseNumber(const std::string& option, const std::string& text) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
        throw ParameterError(option + " expects a number, got '" + text + "'");
    return v;
}

int Arguments::integer(const std::string& name, int fallback) const {
    return has(name) ? parseInteger(name, text(name)) : fallback;
}

double Arguments::number(const std::string& name, double fallback) const {
    return has(name) ? parseNumber(name, text(name)) : fallback;
}

std::vector<std::string> Arguments::list(const std::string& name, const std::vector<std::string>& fallback) const {
    if (!has(name)) return fallback;
    std::vector<std::string> items;
    std::stringstream ss(text(name));
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) items.push_back(item);
    if (items.empty()) throw ParameterError(name + " expects a comma-separated list");
    return items;
}

std::vector<int> Arguments::integers(const std::string& name, const std::vector<int>& fallback) const {
    if (!has(name)) return fallback;
    std::vector<int> values;
    for (const std::string& item : list(name, {})) values.push_back(parseInteger(name, item));
    return values;
}

}  // namespace sdg::cli
