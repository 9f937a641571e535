// The settings table (see the header): the enum names and one row per setting.
#include "sparsedg/decompose/settings_schema.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <limits>
#include <system_error>
#include <type_traits>

#include "sparsedg/core/errors.h"

namespace sdg {

const char* methodName(Method method) { return enumName(method); }

// ---------------------------------------------------------------------------------------------
// Enum names. The order is the display order (--help, studio combo boxes); aliases come last.

namespace {

template <typename Enum>
ChoiceName entry(Enum value, const char* name, const char* label) {
    return {static_cast<int>(value), name, label};
}

}  // namespace

template <>
const std::vector<ChoiceName>& choiceNames<Method>() {
    static const std::vector<ChoiceName> names = {
        entry(Method::DeformationGradient, "dg", "Deformation gradients"),
        entry(Method::Vertex, "vertex", "Vertex SPLOCS"),
        entry(Method::DeformationGradient, "deformation-gradient", nullptr),
        entry(Method::DeformationGradient, "deformation-gradients", nullptr),
        entry(Method::Vertex, "splocs", nullptr),
    };
    return names;
}

template <>
const std::vector<ChoiceName>& choiceNames<Toggle>() {
    static const std::vector<ChoiceName> names = {
        entry(Toggle::On, "on", "On"),
        entry(Toggle::Off, "off", "Off"),
        entry(Toggle::Auto, "auto", "Auto"),
    };
    return names;
}

template <>
const std::vector<ChoiceName>& choiceNames<RigidMotionFit>() {
    static const std::vector<ChoiceName> names = {
        entry(RigidMotionFit::Whole, "whole", "Whole mesh (Kabsch)"),
        entry(RigidMotionFit::DominantPart, "dominant", "Largest rigid part"),
    };
    return names;
}

template <>
const std::vector<ChoiceName>& choiceNames<StretchRepresentation>() {
    static const std::vector<ChoiceName> names = {
        entry(StretchRepresentation::Linear, "linear", "P − I (paper)"),
        entry(StretchRepresentation::Log, "log", "log P"),
    };
    return names;
}

template <>
const std::vector<ChoiceName>& choiceNames<LambdaScaling>() {
    static const std::vector<ChoiceName> names = {
        entry(LambdaScaling::None, "none", "lambda (paper)"),
        entry(LambdaScaling::Sqrt, "sqrt", "lambda · √(b/3)"),
        entry(LambdaScaling::Linear, "linear", "lambda · b/3"),
    };
    return names;
}

template <>
const std::vector<ChoiceName>& choiceNames<LambdaChoice>() {
    static const std::vector<ChoiceName> names = {
        entry(LambdaChoice::Fixed, "fixed", "as given"),
        entry(LambdaChoice::Validation, "validation", "chosen by validation"),
        entry(LambdaChoice::Validation, "auto", nullptr),
    };
    return names;
}

template <>
const std::vector<ChoiceName>& choiceNames<WeightConstraint>() {
    static const std::vector<ChoiceName> names = {
        entry(WeightConstraint::NonNegative, "nonnegative", "0 ≤ w ≤ 1"),
        entry(WeightConstraint::Signed, "signed", "Signed, max |w| = 1"),
        entry(WeightConstraint::Automatic, "auto", "Auto"),
    };
    return names;
}

template <>
const std::vector<ChoiceName>& choiceNames<ComponentSolver>() {
    static const std::vector<ChoiceName> names = {
        entry(ComponentSolver::Automatic, "automatic", "Automatic"),
        entry(ComponentSolver::Admm, "admm", "ADMM (reference schedule)"),
        entry(ComponentSolver::Fast, "fast", "Fast"),
    };
    return names;
}

const char* choiceName(const std::vector<ChoiceName>& names, int value) {
    for (const ChoiceName& c : names)
        if (c.value == value) return c.name;
    throw Error("enumeration value " + std::to_string(value) + " has no name");  // a table above is incomplete
}

namespace {

// "a, b or c": the canonical names, for messages.
std::string choiceList(const std::vector<ChoiceName>& names) {
    std::vector<const char*> canonical;
    for (const ChoiceName& c : names)
        if (c.label) canonical.push_back(c.name);
    std::string text;
    for (size_t i = 0; i < canonical.size(); ++i)
        text += std::string(i == 0 ? "" : i + 1 == canonical.size() ? " or " : ", ") + canonical[i];
    return text;
}

}  // namespace

int choiceValue(const std::vector<ChoiceName>& names, const std::string& name, const std::string& option) {
    for (const ChoiceName& c : names)
        if (name == c.name) return c.value;
    throw ParameterError(option + " expects " + choiceList(names) + ", got '" + name + "'");
}

const char* groupTitle(SettingGroup group) {
    switch (group) {
        case SettingGroup::Main: return "";
        case SettingGroup::BeyondThePaper: return "Beyond the paper";
        case SettingGroup::SolverDetails: return "Solver details";
    }
    return "";
}

// ---------------------------------------------------------------------------------------------
// String forms, independent of the C locale (the studio's QApplication sets the user's).

namespace {

std::string realText(double v) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest exact form
    return std::string(buffer, result.ptr);
}

// A leading '+' is accepted, as strtod did.
const char* numberStart(const std::string& text) {
    return text.c_str() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
}

double parseReal(const std::string& text, const std::string& context) {
    double v = 0;
    const char* end = text.c_str() + text.size();
    const auto result = std::from_chars(numberStart(text), end, v);
    if (text.empty() || result.ec != std::errc() || result.ptr != end || !std::isfinite(v))
        throw ParameterError(context + " expects a number, got '" + text + "'");
    return v;
}

double parseInteger(const std::string& text, const std::string& context) {
    long long v = 0;
    const char* end = text.c_str() + text.size();
    const auto result = std::from_chars(numberStart(text), end, v);
    if (text.empty() || result.ec != std::errc() || result.ptr != end || v < INT_MIN || v > INT_MAX)
        throw ParameterError(context + " expects a whole number, got '" + text + "'");
    return static_cast<double>(v);
}

bool parseBoolean(const std::string& text, const std::string& context) {
    if (text == "true" || text == "1") return true;
    if (text == "false" || text == "0") return false;
    throw ParameterError(context + " expects true or false, got '" + text + "'");
}

}  // namespace

std::string Setting::get(const DecompositionSettings& settings) const {
    const double v = read(settings);
    switch (type) {
        case SettingType::Integer: return std::to_string(static_cast<long long>(v));
        case SettingType::Real: return realText(v);
        case SettingType::Boolean: return v != 0 ? "true" : "false";
        case SettingType::Choice: return choiceName(*choices, static_cast<int>(v));
    }
    return {};
}

void Setting::set(DecompositionSettings& settings, const std::string& text, const std::string& context) const {
    if (word && text == word) {
        applyWord(settings);
        return;
    }
    const std::string who = context.empty() ? name() : context;
    switch (type) {
        case SettingType::Integer: setValue(settings, parseInteger(text, who), who); break;
        case SettingType::Real: setValue(settings, parseReal(text, who), who); break;
        case SettingType::Boolean: setValue(settings, parseBoolean(text, who) ? 1 : 0, who); break;
        case SettingType::Choice: setValue(settings, choiceValue(*choices, text, who), who); break;
    }
}

void Setting::setValue(DecompositionSettings& settings, double value, const std::string& context) const {
    const std::string who = context.empty() ? name() : context;
    const auto text = [&](double v) { return type == SettingType::Integer ? std::to_string(static_cast<long long>(v)) : realText(v); };
    switch (type) {
        case SettingType::Integer:
        case SettingType::Real:
            if (!std::isfinite(value)) throw ParameterError(who + " expects a finite number, got " + realText(value));
            if (type == SettingType::Integer && value != std::floor(value))
                throw ParameterError(who + " expects a whole number, got " + realText(value));
            if (minimumExclusive ? !(value > minimum) : !(value >= minimum))
                throw ParameterError(who + " must be " + (minimumExclusive ? "more than " : "at least ") + text(minimum) +
                                     ", got " + text(value));
            if (value > maximum) throw ParameterError(who + " must be at most " + text(maximum) + ", got " + text(value));
            break;
        case SettingType::Boolean: value = value != 0 ? 1 : 0; break;
        case SettingType::Choice: {
            bool known = false;
            for (const ChoiceName& c : *choices) known = known || c.value == value;
            if (!known) throw ParameterError(who + " expects " + choiceList(*choices) + ", got value " + realText(value));
            break;
        }
    }
    write(settings, value);
}

// ---------------------------------------------------------------------------------------------
// The table.

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

template <typename>
struct MemberPointer;
template <typename Class, typename Type>
struct MemberPointer<Type Class::*> {
    using ClassType = Class;
    using FieldType = Type;
};

// The field `Member` points to, in the settings or in their solver parameters.
template <auto Member, typename Settings>
auto& fieldIn(Settings& settings) {
    if constexpr (std::is_same_v<typename MemberPointer<decltype(Member)>::ClassType, SplocsParams>)
        return settings.solver.*Member;
    else
        return settings.*Member;
}

template <auto Member>
double readField(const DecompositionSettings& settings) {
    const auto v = fieldIn<Member>(settings);
    if constexpr (std::is_enum_v<decltype(v)>)
        return static_cast<int>(v);
    else
        return static_cast<double>(v);
}

template <auto Member>
void writeField(DecompositionSettings& settings, double value) {
    using Type = typename MemberPointer<decltype(Member)>::FieldType;
    if constexpr (std::is_enum_v<Type>)
        fieldIn<Member>(settings) = static_cast<Type>(static_cast<int>(value));
    else if constexpr (std::is_same_v<Type, bool>)
        fieldIn<Member>(settings) = value != 0;
    else
        fieldIn<Member>(settings) = static_cast<Type>(value);
}

// A row under construction; the type and, for enums, the names follow from the field.
class Row {
public:
    Row& stored(const char* attribute, const char* legacyAttribute = nullptr) {
        s_.attribute = attribute;
        s_.legacyAttribute = legacyAttribute;
        return *this;
    }
    Row& olderFilesMean(const char* value) {
        s_.valueInOlderFiles = value;
        return *this;
    }
    Row& cli(const char* option, const char* metavar = nullptr) {
        s_.option = option;
        s_.metavar = metavar;
        return *this;
    }
    Row& shortOption(const char* alias) {
        s_.shortOption = alias;
        return *this;
    }
    Row& flag(const char* option, const char* value) {
        s_.option = option;
        s_.flagValue = value;
        return *this;
    }
    Row& range(double minimum, double maximum) {
        s_.minimum = minimum;
        s_.maximum = maximum;
        return *this;
    }
    Row& above(double minimum) {
        s_.minimum = minimum;
        s_.maximum = kUnbounded;
        s_.minimumExclusive = true;
        return *this;
    }
    Row& label(const char* text, SettingGroup group) {
        s_.label = text;
        s_.group = group;
        return *this;
    }
    Row& word(const char* text, void (*apply)(DecompositionSettings&)) {
        s_.word = text;
        s_.applyWord = apply;
        return *this;
    }
    Row& notInStudio() {
        s_.inStudio = false;
        return *this;
    }
    Row& spin(int decimals, double step, double guiMaximum, const char* suffix = nullptr) {
        s_.decimals = decimals;
        s_.step = step;
        s_.guiMaximum = guiMaximum;
        s_.suffix = suffix;
        return *this;
    }
    Row& special(const char* text) {
        s_.specialValueText = text;
        return *this;
    }
    Row& help(const char* text) {
        s_.help = text;
        return *this;
    }
    operator Setting() const { return s_; }

    template <auto Member>
    friend Row row(const char* id);

private:
    Setting s_;
};

template <auto Member>
Row row(const char* id) {
    using Type = typename MemberPointer<decltype(Member)>::FieldType;
    Row r;
    r.s_.id = id;
    r.s_.read = &readField<Member>;
    r.s_.write = &writeField<Member>;
    if constexpr (std::is_enum_v<Type>) {
        r.s_.type = SettingType::Choice;
        r.s_.choices = &choiceNames<Type>();
    } else if constexpr (std::is_same_v<Type, bool>) {
        r.s_.type = SettingType::Boolean;
    } else if constexpr (std::is_integral_v<Type>) {
        r.s_.type = SettingType::Integer;
        r.s_.maximum = INT_MAX;
    } else {
        r.s_.type = SettingType::Real;
        r.s_.maximum = kUnbounded;
    }
    return r;
}

using S = DecompositionSettings;
using P = SplocsParams;
constexpr SettingGroup kMain = SettingGroup::Main;
constexpr SettingGroup kBeyond = SettingGroup::BeyondThePaper;
constexpr SettingGroup kSolver = SettingGroup::SolverDetails;

std::vector<Setting> buildSchema() {
    return {
        // Main
        row<&S::method>("method").stored("method").cli("--method").label("Method", kMain)
            .help("deformation gradients (Huang et al. 2014, per triangle) or vertex displacements (SPLOCS, "
                  "Neumann et al. 2013, per vertex)"),
        row<&P::components>("components").stored("K").cli("--components", "N").shortOption("-K").range(1, INT_MAX)
            .label("Components K", kMain).spin(0, 1, 1000)
            .help("K, the number of components"),
        row<&P::dMin>("dMin").stored("d_min").cli("--dmin", "D").range(0, kUnbounded)
            .label("d_min", kMain).spin(3, 0.05, 100, " × box")
            .help("support radius below which there is no penalty, as a geodesic distance in normalised units "
                  "(the longest side of the animation's bounding box is 1)"),
        row<&P::dMax>("dMax").stored("d_max").cli("--dmax", "D").range(0, kUnbounded)
            .label("d_max", kMain).spin(3, 0.05, 100, " × box")
            .help("support radius beyond which the penalty is full, in the same units; larger than d_min"),
        row<&P::lambda>("lambda").stored("lambda").cli("--lambda", "L").range(0, kUnbounded)
            .label("lambda", kMain).spin(3, 1, 1000)
            .word("auto", [](S& s) { s.lambdaChoice = LambdaChoice::Validation; })
            .help("sparsity weight lambda, in the data scaled by 1/std(X); 'auto' chooses it by validation "
                  "(--lambda-choice validation)"),
        row<&S::lambdaChoice>("lambdaChoice").stored("lambda_choice").olderFilesMean("fixed")
            .cli("--lambda-choice").label("lambda from", kMain)
            .help("fixed: the lambda given; validation: each of 1, 2, 4, 8, 16 decomposes three quarters of the "
                  "training frames and the one that reproduces the other quarter best (vertex E_rms, the most "
                  "local within 2%) is used, reported with the result (costs five extra decompositions)"),
        row<&P::iterations>("iterations").stored("iterations").cli("--iterations", "N").range(1, INT_MAX)
            .label("Iterations", kMain).spin(0, 1, 10000)
            .help("outer iterations of the solver (at most, when a tolerance stops it earlier)"),
        row<&S::align>("align").stored("align").flag("--align", "true")
            .label("Rigid alignment onto frame 0", kMain)
            .help("remove each frame's rigid motion (Kabsch onto frame 0) first; the motion is discarded"),
        row<&S::threads>("threads").cli("--threads", "N").range(0, INT_MAX)
            .label("Threads", kMain).spin(0, 1, 256).special("All cores")
            .help("threads of the decomposition, 0 = all cores; fewer leave cores for other work, and the result "
                  "does not depend on it"),
        row<&P::compat>("compat").stored("compat", "solver_compat").flag("--compat", "true")
            .label("Reference compatibility", kMain).notInStudio()
            .help("reproduce the reference SPLOCS implementation step by step: no normalisation or alignment, its "
                  "geodesics (--heat-m 10 unless given), its 10 x 10 ADMM schedule and its defects; implies --paper"),

        // Beyond the paper (docs/method.md section 9; --paper restores the paper's choice for each)
        row<&S::globalMotion>("globalMotion").stored("global_motion").cli("--global-motion")
            .label("Global motion", kBeyond)
            .help("remove each frame's rigid motion before the features, keep it and re-apply it to frames (auto: "
                  "on for dg when a frame moves rigidly by more than 5 degrees or 5% of the diagonal, off for "
                  "vertex); takes precedence over rigid alignment"),
        row<&S::globalMotionFit>("globalMotionFit").stored("global_motion_fit").olderFilesMean("whole")
            .cli("--global-motion-fit").label("Motion removed", kBeyond)
            .help("the rigid motion global motion removes: that of the largest rigid part (dominant) or the "
                  "whole mesh's least-squares fit (whole); deformation gradients only: --align and vertex SPLOCS "
                  "always fit the whole mesh"),
        row<&S::connectedSupports>("connectedSupports").stored("connected_supports").olderFilesMean("off")
            .cli("--connected-supports").label("Connected supports", kBeyond)
            .help("a converged component keeps only its heaviest connected region of elements at 1% of its "
                  "peak; its other regions (a distant limb whose motion merely correlates) are set to zero "
                  "(auto: on for dg, off for vertex and --compat)"),
        row<&S::rotationLifting>("rotationLifting").stored("rotation_lifting").cli("--rotation-lifting")
            .label("Rotations past 180°", kBeyond)
            .help("consistent rotation vectors for limbs that turn past half a turn (auto: when a rotation exceeds "
                  "0.9 pi)"),
        row<&S::stretch>("stretch").stored("stretch").cli("--stretch").label("Stretch", kBeyond)
            .help("stretch features P - I (the paper's) or log P, which keeps a few extremely stretched triangles "
                  "from dominating"),
        row<&S::lambdaScaling>("lambdaScaling").stored("lambda_scaling").cli("--lambda-scaling")
            .label("Sparsity per block", kBeyond)
            .help("sparsity weight per block of b numbers (b = 9 for gradients, 3 for vertices): lambda, "
                  "lambda sqrt(b/3) or lambda b/3"),
        row<&S::sliverGuard>("sliverGuard").stored("sliver_guard").olderFilesMean("0").cli("--sliver-guard", "Q")
            .range(0, 1).label("Sliver guard", kBeyond).spin(3, 0.01, 1).special("Off")
            .help("triangles of reference quality (4 sqrt(3) area / sum of squared edges, 1 = equilateral) below "
                  "Q take their neighbours' mean features, so that vertex noise on a sliver cannot take a "
                  "component (dg only; 0 = off)"),
        row<&P::tolerance>("tolerance").stored("tolerance").cli("--tolerance", "T").range(0, kUnbounded)
            .label("Tolerance", kBeyond).spin(5, 0.0005, 0.5)
            .help("stop when the objective falls by less than this share per iteration (0 = run all iterations)"),

        // Solver details
        row<&P::rho>("rho").stored("rho").cli("--rho", "R").above(0)
            .label("ADMM penalty rho", kSolver).spin(3, 1, 10000)
            .help("ADMM penalty of the component step"),
        row<&P::admmIterations>("admmIterations").stored("admm_iterations").cli("--admm-iterations", "N")
            .range(1, INT_MAX).label("ADMM steps", kSolver).spin(0, 1, 1000)
            .help("ADMM steps per component update"),
        row<&S::heatTimeFactor>("heatTimeFactor").stored("heat_time_factor").cli("--heat-m", "M").above(0)
            .label("Heat time factor m", kSolver).spin(2, 0.5, 1000)
            .help("time factor m of the heat method for geodesic distances (--compat uses 10)"),
        row<&P::constraint>("constraint").stored("constraint").cli("--weight-constraint")
            .label("Weights", kSolver)
            .help("weights in [-1, 1] with max |w| = 1 (signed) or in [0, 1] (nonnegative, the paper's first "
                  "option); auto: signed for dg, whose joints bend both ways from the rest pose, nonnegative "
                  "for vertex and --paper"),
        row<&P::componentSolver>("componentSolver").stored("component_solver").cli("--component-solver")
            .label("Component step", kSolver)
            .help("admm: the reference schedule, all ADMM steps in double precision; fast: half the steps, "
                  "over-relaxed, single-precision products, ends no higher (see README); automatic: admm with "
                  "--compat, else fast"),
    };
}

void setCompatPreset(DecompositionSettings& settings) {
    settings.setPaperMode();
    settings.solver.compat = true;
    settings.heatTimeFactor = 10.0;  // the reference's geodesics
}

}  // namespace

const std::vector<Setting>& settingsSchema() {
    static const std::vector<Setting> schema = buildSchema();
    return schema;
}

const Setting& settingById(const std::string& id) {
    for (const Setting& s : settingsSchema())
        if (id == s.id) return s;
    throw ParameterError("there is no setting '" + id + "'");
}

const std::vector<SettingsPreset>& settingsPresets() {
    static const std::vector<SettingsPreset> presets = {
        {"--paper",
         "the paper's exact behaviour for every setting beyond the paper, and its schedule (10 iterations, no "
         "tolerance); implied by --compat",
         [](DecompositionSettings& s) { s.setPaperMode(); }},
        {"--compat", nullptr, &setCompatPreset},
    };
    return presets;
}

DecompositionSettings settingsFromOptions(const std::map<std::string, std::string>& given) {
    DecompositionSettings settings;
    for (const SettingsPreset& preset : settingsPresets())
        if (given.count(preset.option)) preset.apply(settings);
    for (const Setting& s : settingsSchema()) {
        if (!s.option) continue;
        const auto it = given.find(s.option);
        if (it != given.end()) s.set(settings, s.flagValue ? s.flagValue : it->second);
    }
    return settings;
}

bool sameResultParameters(const DecompositionSettings& a, const DecompositionSettings& b) {
    // A lambda chosen by validation is the choice's outcome, not a parameter: two settings that
    // both ask for the choice agree whatever lambda each holds.
    const bool bothChoose = a.lambdaChoice == LambdaChoice::Validation && b.lambdaChoice == LambdaChoice::Validation;
    for (const Setting& s : settingsSchema()) {
        if (bothChoose && std::string(s.id) == "lambda") continue;
        if (s.isResultParameter() && !s.same(a, b)) return false;
    }
    return true;
}

}  // namespace sdg
