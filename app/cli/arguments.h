#pragma once
// A small strict command-line parser: every option is declared, unknown ones are errors.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace sdg::cli {

class Arguments {
public:
    // `flags` take no value; `options` take one. Aliases like -K / --components map to one name.
    Arguments(int argc, char** argv, int first, const std::set<std::string>& flags,
              const std::set<std::string>& options, const std::map<std::string, std::string>& aliases = {});

    bool has(const std::string& name) const { return values_.count(name) > 0; }
    std::string text(const std::string& name, const std::string& fallback = {}) const;
    int integer(const std::string& name, int fallback) const;
    double number(const std::string& name, double fallback) const;
    std::vector<int> integers(const std::string& name, const std::vector<int>& fallback) const;
    std::vector<std::string> list(const std::string& name, const std::vector<std::string>& fallback) const;
    const std::vector<std::string>& positional() const { return positional_; }
    // Every option given, by its long name (flags map to "1").
    const std::map<std::string, std::string>& values() const { return values_; }

private:
    std::map<std::string, std::string> values_;
    std::vector<std::string> positional_;
};

int parseInteger(const std::string& option, const std::string& text);
double parseNumber(const std::string& option, const std::string& text);

}  // namespace sdg::cli
