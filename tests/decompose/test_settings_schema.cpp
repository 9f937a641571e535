// The settings table: every setting round-trips, for several values, through the command line,
// the string the studio stores (QSettings) and the result file; bad values are ParameterErrors
// naming the option; version-1 attribute names and types are kept; --help lists every option.
#include <catch2/catch.hpp>

#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/result_file.h"
#include "sparsedg/decompose/settings_schema.h"
#include "../support.h"

// The library links HDF5 privately; Debian's serial headers are reachable from /usr/include.
#if __has_include(<hdf5.h>)
#include <hdf5.h>
#elif __has_include(<hdf5/serial/hdf5.h>)
#include <hdf5/serial/hdf5.h>
#endif

using namespace sdg;

namespace {

// Valid values of `s` as its field holds them: every enum value, both booleans, and numbers at
// and near the bottom of the range, with reals that are not round in binary.
std::vector<double> sampleValues(const Setting& s) {
    std::vector<double> values;
    switch (s.type) {
        case SettingType::Choice:
            for (const ChoiceName& c : *s.choices)
                if (c.label) values.push_back(c.value);
            break;
        case SettingType::Boolean: values = {0, 1}; break;
        case SettingType::Integer: {
            const double low = s.minimum + (s.minimumExclusive ? 1 : 0);
            values = {low, low + 1, low + 41};
            break;
        }
        case SettingType::Real: {
            const double low = s.minimumExclusive ? s.minimum + 1e-300 : s.minimum;
            values = {low, 1.0 / 3.0, 0.1 + 0.2, std::nextafter(s.value(DecompositionSettings()), 1e300),
                      12345.678901234567, M_PI * 1e-5, 6.02214076e23};
            break;
        }
    }
    if (s.type == SettingType::Choice || s.type == SettingType::Boolean) return values;
    std::vector<double> valid;
    for (double v : values)
        if (v <= s.maximum) valid.push_back(v);
    return valid;
}

DecompositionSettings with(const Setting& s, double value) {
    DecompositionSettings settings;
    s.setValue(settings, value);
    return settings;
}

// Every setting but `except` as in `expected`.
void checkOthersUnchanged(const DecompositionSettings& actual, const DecompositionSettings& expected, const Setting& except) {
    for (const Setting& other : settingsSchema()) {
        if (&other == &except) continue;
        INFO("setting " << other.id);
        CHECK(other.value(actual) == other.value(expected));
    }
}

// A small decomposition whose arrays fit its settings (K, method), so that any settings can be saved.
Decomposition decompositionWith(const DecompositionSettings& settings) {
    const TriangleMesh mesh = test::grid(1.0, 0.5, 3, 2);
    Decomposition d;
    d.settings = settings;
    d.faces = mesh.faces;
    d.reference = mesh.vertices;
    const int F = 3, K = settings.solver.components, E = d.elementCount(), b = d.blockSize();
    d.frameNames = {"a.obj", "b.obj", "c.obj"};
    d.solution.weights = Eigen::MatrixXd::Constant(F, K, 0.5);
    d.solution.components = Eigen::MatrixXd::Constant(K, b * E, 0.25);
    d.solution.penalties = Eigen::MatrixXd::Constant(K, E, 1.0);
    for (int k = 0; k < K; ++k) d.solution.centres.push_back(k % E);
    d.solution.objective = {3.0, 2.0};
    d.solution.iterationsRun = 2;
    return d;
}

template <typename F>
std::string parameterErrorOf(F&& f) {
    try {
        f();
    } catch (const ParameterError& e) {
        return e.what();
    }
    FAIL("no ParameterError thrown");
    return {};
}

}  // namespace

TEST_CASE("settings schema: the table is consistent", "[settings]") {
    std::set<std::string> ids, attributes, options;
    for (const Setting& s : settingsSchema()) {
        INFO("setting " << s.id);
        CHECK(ids.insert(s.id).second);
        CHECK(s.label != nullptr);
        CHECK(s.help != nullptr);
        CHECK(s.read != nullptr);
        CHECK(s.write != nullptr);
        if (s.attribute) CHECK(attributes.insert(s.attribute).second);
        if (s.legacyAttribute) CHECK(attributes.insert(s.legacyAttribute).second);
        if (s.valueInOlderFiles) {
            DecompositionSettings older;
            CHECK_NOTHROW(s.set(older, s.valueInOlderFiles));
        }
        if (s.option) CHECK(options.insert(s.option).second);
        if (s.shortOption) CHECK(options.insert(s.shortOption).second);
        CHECK((s.type == SettingType::Choice) == (s.choices != nullptr));
        if (s.type == SettingType::Integer || s.type == SettingType::Real) CHECK(s.minimum <= s.maximum);
        // The default is a valid value.
        DecompositionSettings d;
        CHECK_NOTHROW(s.set(d, s.defaultText()));
        CHECK(s.value(d) == s.value(DecompositionSettings()));
    }
    // A preset without help is a setting's flag, documented there.
    for (const SettingsPreset& p : settingsPresets()) CHECK((options.count(p.option) > 0) == (p.help == nullptr));
    // Today's studio keys and the result parameters; threads is no parameter of the result.
    for (const char* id : {"method", "components", "dMin", "dMax", "lambda", "iterations", "align", "globalMotion",
                           "rotationLifting", "stretch", "lambdaScaling", "tolerance", "threads"})
        CHECK(settingById(id).inStudio);
    CHECK_FALSE(settingById("threads").isResultParameter());
    CHECK_FALSE(settingById("compat").inStudio);
    CHECK_THROWS_AS(settingById("nope"), ParameterError);
}

TEST_CASE("settings schema: enum names round-trip, aliases are read", "[settings]") {
    auto check = [](const std::vector<ChoiceName>& names) {
        for (const ChoiceName& c : names) {
            CHECK(choiceValue(names, c.name, "--x") == c.value);
            if (c.label) CHECK(std::string(choiceName(names, c.value)) == c.name);
        }
    };
    check(choiceNames<Method>());
    check(choiceNames<Toggle>());
    check(choiceNames<StretchRepresentation>());
    check(choiceNames<LambdaScaling>());
    check(choiceNames<WeightConstraint>());
    check(choiceNames<ComponentSolver>());
    CHECK(parseEnum<Method>("splocs", "--method") == Method::Vertex);
    CHECK(parseEnum<Method>("deformation-gradients", "--method") == Method::DeformationGradient);
    CHECK(std::string(enumName(StretchRepresentation::Log)) == "log");
    CHECK(std::string(methodName(Method::Vertex)) == "vertex");
    CHECK_THAT(parameterErrorOf([] { parseEnum<Toggle>("maybe", "--global-motion"); }),
               Catch::Contains("--global-motion") && Catch::Contains("maybe") && Catch::Contains("on, off or auto"));
}

TEST_CASE("settings schema: every setting round-trips through the CLI, the stored string and the result file",
          "[settings]") {
    test::TempDir dir;
    for (const Setting& s : settingsSchema()) {
        const std::vector<double> values = sampleValues(s);
        int nonDefault = 0;
        for (double v : values) nonDefault += v != s.value(DecompositionSettings());
        INFO("setting " << s.id);
        CHECK(nonDefault >= 1);
        CHECK(values.size() >= 2);
        for (double v : values) {
            const DecompositionSettings expected = with(s, v);
            const std::string text = s.get(expected);
            INFO("value " << text);

            // The stored string (QSettings, HDF5 string attributes): the table's form, read back exactly.
            DecompositionSettings stored;
            s.set(stored, text);
            CHECK(s.value(stored) == v);
            if (s.type == SettingType::Boolean) CHECK(text == (v != 0 ? "true" : "false"));
            if (s.type == SettingType::Choice) CHECK(text == choiceName(*s.choices, static_cast<int>(v)));
            if (s.type == SettingType::Real) {
                // Typed with 17 digits, as a user might, it is the same number.
                char digits[64];
                std::snprintf(digits, sizeof digits, "%.17g", v);
                DecompositionSettings typed;
                s.set(typed, digits);
                CHECK(s.value(typed) == v);
            }

            // The command line, parsed as the CLI parses it: the option sets this setting only.
            if (s.option && (!s.flagValue || text == s.flagValue)) {
                const DecompositionSettings parsed = settingsFromOptions({{s.option, s.flagValue ? "1" : text}});
                CHECK(s.value(parsed) == v);
                if (std::string(s.option) != "--compat") checkOthersUnchanged(parsed, expected, s);
            }

            // The result file: saved and loaded, the value is back bit for bit (threads is not stored).
            const std::string path = dir.file(std::string(s.id) + ".h5");
            saveDecomposition(path, decompositionWith(expected));
            const Decomposition loaded = loadDecomposition(path);
            CHECK(s.value(loaded.settings) == (s.isResultParameter() ? v : s.value(DecompositionSettings())));
            if (s.isResultParameter()) CHECK(sameResultParameters(loaded.settings, expected));
        }
    }
}

TEST_CASE("settings schema: unknown names and out-of-range values are ParameterErrors naming the option", "[settings]") {
    for (const Setting& s : settingsSchema()) {
        INFO("setting " << s.id);
        DecompositionSettings d;
        const std::string name = s.name();
        CHECK_THAT(parameterErrorOf([&] { s.set(d, "bogus"); }), Catch::Contains(name) && Catch::Contains("bogus"));
        CHECK_THAT(parameterErrorOf([&] { s.set(d, ""); }), Catch::Contains(name));
        if (s.type == SettingType::Integer || s.type == SettingType::Real) {
            const double below = s.minimumExclusive ? s.minimum : s.minimum - 1;
            CHECK_THAT(parameterErrorOf([&] { s.setValue(d, below); }), Catch::Contains(name));
            CHECK_THAT(parameterErrorOf([&] { s.set(d, s.type == SettingType::Integer ? std::to_string(static_cast<long long>(below))
                                                                                       : std::to_string(below)); }),
                       Catch::Contains(name) && Catch::Contains("must be"));
            CHECK_THAT(parameterErrorOf([&] { s.set(d, "nan"); }), Catch::Contains(name));
            CHECK_THAT(parameterErrorOf([&] { s.set(d, "inf"); }), Catch::Contains(name));
        }
        if (s.type == SettingType::Integer) {
            CHECK_THAT(parameterErrorOf([&] { s.set(d, "2147483648"); }), Catch::Contains(name));
            CHECK_THAT(parameterErrorOf([&] { s.set(d, "1.5"); }), Catch::Contains("whole number"));
            CHECK_THAT(parameterErrorOf([&] { s.setValue(d, 2.5); }), Catch::Contains("whole number"));
        }
        if (s.type == SettingType::Choice)
            CHECK_THAT(parameterErrorOf([&] { s.setValue(d, 99); }), Catch::Contains(name));
        // A failed set changes nothing.
        CHECK(sameResultParameters(d, DecompositionSettings()));
    }
    CHECK_THAT(parameterErrorOf([] { settingsFromOptions({{"--stretch", "cubic"}}); }),
               Catch::Contains("--stretch") && Catch::Contains("cubic") && Catch::Contains("linear or log"));
    CHECK_THAT(parameterErrorOf([] { settingsFromOptions({{"--components", "0"}}); }),
               Catch::Contains("--components must be at least 1"));
    CHECK_THAT(parameterErrorOf([] { settingsFromOptions({{"--rho", "0"}}); }), Catch::Contains("--rho must be more than 0"));
    // Messages name the context they are given (the studio's key, a result file's attribute).
    DecompositionSettings d;
    CHECK_THAT(parameterErrorOf([&] { settingById("dMin").set(d, "-1", "decomposition/dMin"); }),
               Catch::Contains("decomposition/dMin"));
}

TEST_CASE("settings schema: presets come before explicit options", "[settings]") {
    const DecompositionSettings compat = settingsFromOptions({{"--compat", "1"}});
    CHECK(compat.solver.compat);
    CHECK(compat.heatTimeFactor == 10.0);
    CHECK(compat.solver.iterations == 10);
    CHECK(compat.solver.tolerance == 0.0);
    CHECK(compat.stretch == StretchRepresentation::Linear);
    CHECK(compat.lambdaScaling == LambdaScaling::None);
    CHECK(compat.sliverGuard == 0.0);
    CHECK(compat.globalMotion == Toggle::Off);
    CHECK(settingsFromOptions({{"--compat", "1"}, {"--heat-m", "3"}}).heatTimeFactor == 3.0);
    const DecompositionSettings paper = settingsFromOptions({{"--paper", "1"}, {"--iterations", "7"}, {"--stretch", "log"}});
    CHECK(paper.solver.iterations == 7);
    CHECK(paper.stretch == StretchRepresentation::Log);
    CHECK(paper.rotationLifting == Toggle::Off);
    CHECK_FALSE(paper.solver.compat);
    CHECK(paper.heatTimeFactor == 1.0);
    // Options of the command, not settings, are left alone.
    CHECK(sameResultParameters(settingsFromOptions({{"--output", "x.h5"}}), DecompositionSettings()));
    CHECK(settingsFromOptions({{"--weight-constraint", "signed"}}).solver.constraint == WeightConstraint::Signed);
}

TEST_CASE("settings schema: sameResultParameters compares every parameter of the result, not threads", "[settings]") {
    for (const Setting& s : settingsSchema()) {
        INFO("setting " << s.id);
        for (double v : sampleValues(s)) {
            if (v == s.value(DecompositionSettings())) continue;
            CHECK(sameResultParameters(with(s, v), DecompositionSettings()) == !s.isResultParameter());
        }
    }
}

#if H5_VERSION_GE(1, 10, 0)
TEST_CASE("settings schema: the result file keeps version 1's attribute names and types", "[settings]") {
    test::TempDir dir;
    const std::string path = dir.file("r.h5");
    DecompositionSettings settings;
    settings.solver.components = 2;
    saveDecomposition(path, decompositionWith(settings));
    enum Kind { Int32, Float64, Text };
    const std::vector<std::pair<const char*, Kind>> version1 = {
        {"method", Text}, {"K", Int32}, {"d_min", Float64}, {"d_max", Float64}, {"lambda", Float64},
        {"rho", Float64}, {"iterations", Int32}, {"admm_iterations", Int32}, {"tolerance", Float64},
        {"constraint", Text}, {"component_solver", Text}, {"compat", Int32}, {"solver_compat", Int32},
        {"align", Int32}, {"heat_time_factor", Float64}, {"global_motion", Text}, {"rotation_lifting", Text},
        {"stretch", Text}, {"lambda_scaling", Text}};
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    for (const auto& [name, kind] : version1) {
        INFO("attribute " << name);
        REQUIRE(H5Aexists(file, name) > 0);
        const hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
        const hid_t type = H5Aget_type(attribute);
        const H5T_class_t cls = H5Tget_class(type);
        if (kind == Int32) {
            CHECK(cls == H5T_INTEGER);
            CHECK(H5Tget_size(type) == 4);
            CHECK(H5Tget_sign(type) == H5T_SGN_2);
        } else if (kind == Float64) {
            CHECK(cls == H5T_FLOAT);
            CHECK(H5Tget_size(type) == 8);
        } else {
            CHECK(cls == H5T_STRING);
            CHECK(H5Tis_variable_str(type) == 0);  // fixed-length, as older readers expect
        }
        H5Tclose(type);
        H5Aclose(attribute);
    }
    H5Fclose(file);
    // A value out of range is an InputError naming the file and the attribute; so is a missing
    // attribute that has no value for older files.
    auto damage = [&](double rhoValue, const char* deleted) {
        const hid_t rw = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        REQUIRE(rw >= 0);
        const hid_t rho = H5Aopen(rw, "rho", H5P_DEFAULT);
        REQUIRE(H5Awrite(rho, H5T_NATIVE_DOUBLE, &rhoValue) >= 0);
        H5Aclose(rho);
        if (deleted) REQUIRE(H5Adelete(rw, deleted) >= 0);
        H5Fclose(rw);
    };
    damage(-1.0, nullptr);
    CHECK_THAT(test::inputErrorOf([&] { loadDecomposition(path); }),
               Catch::Contains(path) && Catch::Contains("attribute rho") && Catch::Contains("more than 0"));
    damage(10.0, "stretch");
    REQUIRE(!settingById("stretch").valueInOlderFiles);
    CHECK_THAT(test::inputErrorOf([&] { loadDecomposition(path); }),
               Catch::Contains(path) && Catch::Contains("attribute stretch is missing"));
}
#endif

TEST_CASE("settings schema: decompose --help lists every option of the table with its default", "[settings][cli]") {
    std::string decompose, evaluate;
    REQUIRE(test::runCli("decompose --help", &decompose) == 0);
    REQUIRE(test::runCli("evaluate --help", &evaluate) == 0);
    for (const Setting& s : settingsSchema()) {
        if (!s.option) continue;
        INFO("setting " << s.id);
        CHECK_THAT(decompose, Catch::Contains(std::string("  ") + (s.shortOption ? s.shortOption + std::string(", ") : "") +
                                              s.option));
        CHECK_THAT(evaluate, Catch::Contains(s.option));
        if (!s.flagValue) CHECK_THAT(decompose, Catch::Contains("(default " + s.defaultText() + ")"));
        if (s.type == SettingType::Choice && !s.flagValue)
            for (const ChoiceName& c : *s.choices)
                if (c.label) CHECK_THAT(decompose, Catch::Contains(c.name));
    }
    for (const SettingsPreset& p : settingsPresets()) CHECK_THAT(decompose, Catch::Contains(p.option));
}
