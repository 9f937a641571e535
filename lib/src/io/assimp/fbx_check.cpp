// What an FBX file must not hold before Assimp reads it (see the header).
#include "fbx_check.h"

#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "sparsedg/core/errors.h"

namespace sdg::assimp {

namespace {

constexpr std::string_view kBinaryMagic("Kaydara FBX Binary  \0", 21);
constexpr size_t kFirstRecord = 27;  // magic, 2 bytes, the uint32 version
constexpr size_t kMaxDepth = 64;     // real files nest a few levels; deeper is left to Assimp
// Deflate turns at most 1032 bytes into one (zlib's technical details): a compressed array that
// says it holds more than that is damaged.
constexpr uint64_t kMaxInflation = 1032;
constexpr double kTicksPerSecond = 46186158000.0;  // FBX time (KTime)
constexpr int64_t kStackTimeMargin = 10000;        // Assimp's widening of a stack's time range

template <typename T>
T read(std::string_view bytes, size_t at) {
    T value;
    std::memcpy(&value, bytes.data() + at, sizeof value);
    return value;
}

std::string number(uint64_t n) { return std::to_string(n); }

std::string shortNumber(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", x);
    return text;
}

// How far the values travel between consecutive keys, in all; infinite for an infinite value
// (Assimp's converter casts the infinite count of keys it would insert). NaN steps insert
// nothing there and are left to the importer's own check of the frames.
double travel(const std::vector<double>& values) {
    double total = 0;
    for (size_t i = 0; i < values.size(); ++i) {
        if (std::isinf(values[i])) return std::numeric_limits<double>::infinity();
        if (i == 0) continue;
        const double step = std::abs(values[i] - values[i - 1]);
        if (std::isfinite(step)) total += step;
    }
    return total;
}

// `line`: 0 in a binary file, where `where` names the byte.
void checkTravel(const std::vector<double>& values, const std::string& path, long line, const std::string& where) {
    const double total = travel(values);
    if (total > kMaxCurveTravel)
        throw InputError(path, line, where + ": an animation curve whose " + std::to_string(values.size()) + " values travel " +
                                      shortNumber(total) + " between their keys, more than " + shortNumber(kMaxCurveTravel) +
                                      " (a damaged file)");
}

// The animation's times: each stack's LocalStart and LocalStop, each curve's key times. `line`:
// 0 in a binary file, where `where` names the byte.
struct FbxTimes {
    // A time as Assimp reads it: from the stack's own P record when that is a KTime with its
    // value, else from the stacks' template (Definitions), else 0.
    struct Stack {
        long line;
        std::string where;
        std::optional<int64_t> start, stop;
    };
    struct Curve {
        long line;
        std::string where;
        std::vector<int64_t> keys;
    };
    std::vector<Stack> stacks;
    std::optional<int64_t> templateStart, templateStop;
    std::vector<Curve> curves;

    int64_t startOf(const Stack& s) const { return s.start.value_or(templateStart.value_or(0)); }
    int64_t stopOf(const Stack& s) const { return s.stop.value_or(templateStop.value_or(0)); }
};

std::string seconds(int64_t ticks) { return shortNumber(static_cast<double>(ticks) / kTicksPerSecond) + " s"; }

// For an error: the times a stack does not give as KTime values, which Assimp takes from the
// stacks' template or as 0.
std::string defaultedNote(const FbxTimes::Stack& stack) {
    if (stack.start && stack.stop) return {};
    const std::string which = !stack.start && !stack.stop ? "LocalStart and LocalStop are" : !stack.start ? "LocalStart is" : "LocalStop is";
    return " (its " + which + " no KTime value: the template's, or 0)";
}

// What Assimp 5.2's FBX converter cannot take (it aborts on a failed assertion, or overflows):
// a curve without keys; a time beyond kMaxFbxTime; a stack whose LocalStart is after its
// LocalStop; and, when every stack has a time range, a curve none of whose keys falls in any of
// them (it keeps a curve's keys within 10,000 ticks of its stack's range, and a node whose keys
// it all drops leaves it no key to interpolate: a fuzzed file whose stack started after it
// stopped aborted `sparsedg info`).
void checkTimes(const FbxTimes& times, const std::string& path) {
    const auto beyond = [](int64_t t) { return t > kMaxFbxTime || t < -kMaxFbxTime; };
    bool everyStackHasRange = !times.stacks.empty();
    for (const FbxTimes::Stack& stack : times.stacks) {
        const int64_t start = times.startOf(stack), stop = times.stopOf(stack);
        for (const int64_t t : {start, stop})
            if (beyond(t))
                throw InputError(path, stack.line, stack.where + ": an animation stack whose time " + std::to_string(t) +
                                                       " is beyond any animation (a damaged file)");
        if (start > stop)
            throw InputError(path, stack.line, stack.where + ": an animation stack whose LocalStart (" + seconds(start) +
                                                   ") is after its LocalStop (" + seconds(stop) + ")" +
                                                   defaultedNote(stack) +
                                                   " (a damaged file)");
        everyStackHasRange = everyStackHasRange && (start != 0 || stop != 0);
    }
    for (const FbxTimes::Curve& curve : times.curves) {
        if (curve.keys.empty()) throw InputError(path, curve.line, curve.where + ": an animation curve without keys (a damaged file)");
        bool inRange = !everyStackHasRange;
        for (const int64_t t : curve.keys) {
            if (beyond(t))
                throw InputError(path, curve.line, curve.where + ": an animation key at time " + std::to_string(t) +
                                                       ", beyond any animation (a damaged file)");
            for (const FbxTimes::Stack& stack : times.stacks)
                inRange = inRange || (t >= times.startOf(stack) - kStackTimeMargin && t <= times.stopOf(stack) + kStackTimeMargin);
        }
        if (!inRange)
            throw InputError(path, curve.line, curve.where + ": an animation curve whose " + number(curve.keys.size()) +
                                                   " keys, from " + seconds(curve.keys.front()) + " to " + seconds(curve.keys.back()) +
                                                   ", all lie outside the time range of every animation stack (" +
                                                   seconds(times.startOf(times.stacks.front())) + " to " +
                                                   seconds(times.stopOf(times.stacks.front())) +
                                                   (times.stacks.size() > 1 ? ", ..." : "") + ") (a damaged file)");
    }
}

// One array property of a binary record (`at`: its type code). Returns the bytes it takes, 0 when
// it runs past the properties (left to Assimp). Refuses a count its bytes cannot hold; with `raw`,
// the array's values as stored (inflated when compressed), empty when they do not inflate.
size_t arrayProperty(std::string_view props, size_t at, const std::string& path, const std::string& where,
                     std::string* raw) {
    if (props.size() - at < 13) return 0;
    const char type = props[at];
    const uint64_t stride = type == 'd' || type == 'l' ? 8 : type == 'b' ? 1 : 4;
    const uint64_t count = read<uint32_t>(props, at + 1), encoding = read<uint32_t>(props, at + 5),
                   stored = read<uint32_t>(props, at + 9);
    if (stored > props.size() - at - 13) return 0;
    const uint64_t bytes = count * stride;
    if ((encoding == 0 && stored != bytes) || (encoding == 1 && bytes > kMaxInflation * stored + 64))
        throw InputError(path, 0, where + ": an array of " + number(count) + " values in " + number(stored) +
                                      (encoding == 1 ? " compressed" : "") + " bytes (a damaged file)");
    if (raw && (encoding == 0 || encoding == 1)) {
        raw->assign(static_cast<size_t>(bytes), '\0');
        const char* data = props.data() + at + 13;
        if (encoding == 1) {
            uLongf length = static_cast<uLongf>(bytes);
            if (uncompress(reinterpret_cast<Bytef*>(raw->data()), &length, reinterpret_cast<const Bytef*>(data),
                           static_cast<uLong>(stored)) != Z_OK ||
                length != bytes)
                raw->clear();  // not a zlib stream of that size: Assimp refuses it
        } else {
            std::memcpy(raw->data(), data, static_cast<size_t>(bytes));
        }
    }
    return 13 + stored;
}

// What the check reads from a record's properties: a P record's name and KTime value, the first
// array (KeyValueFloat's values, KeyTime's times) as stored.
struct Properties {
    std::string_view firstString, secondString;
    bool fifthIsInteger = false;  // a P record's value: its fifth property, an int64 ('L')
    int64_t fifth = 0;
    char arrayType = 0;
    std::string array;
};

// The KTime value of P record `props` if it is the property `name` as Assimp reads it: type
// "KTime" and an int64 value.
bool stackTime(const Properties& props, std::string_view name, int64_t* value) {
    if (props.firstString != name || props.secondString != "KTime" || !props.fifthIsInteger) return false;
    *value = props.fifth;
    return true;
}

// The properties of one record, each array's count checked; with `wantArray` the first array's
// values are kept.
Properties readProperties(std::string_view props, uint64_t propertyCount, bool wantArray, const std::string& path,
                          const std::string& where) {
    Properties out;
    size_t at = 0;
    for (uint64_t p = 0; p < propertyCount && at < props.size(); ++p) {
        size_t length = 0;
        switch (props[at]) {
            case 'Y': length = 3; break;
            case 'C': length = 2; break;
            case 'I': case 'F': length = 5; break;
            case 'D': length = 9; break;
            case 'L':
                length = 9;
                if (p == 4 && props.size() - at >= 9) {
                    out.fifthIsInteger = true;
                    out.fifth = read<int64_t>(props, at + 1);
                }
                break;
            case 'S': case 'R':
                if (props.size() - at < 5) return out;
                length = 5 + static_cast<size_t>(read<uint32_t>(props, at + 1));
                if (p < 2 && props[at] == 'S' && length <= props.size() - at)
                    (p == 0 ? out.firstString : out.secondString) = props.substr(at + 5, length - 5);
                break;
            case 'f': case 'd': case 'l': case 'i': case 'b': {
                const bool keep = wantArray && out.arrayType == 0;
                if (keep) out.arrayType = props[at];
                length = arrayProperty(props, at, path, where, keep ? &out.array : nullptr);
                break;
            }
            default: return out;  // not a property type: Assimp's to refuse
        }
        if (length == 0 || length > props.size() - at) return out;
        at += length;
    }
    return out;
}

// The values of an array property as numbers (KeyValueFloat: float or double; KeyTime: int64).
template <typename T>
std::vector<T> arrayValues(const Properties& props) {
    std::vector<T> values;
    const std::string& raw = props.array;
    const size_t stride = props.arrayType == 'f' ? 4 : 8;
    for (size_t at = 0; at + stride <= raw.size(); at += stride) {
        if (props.arrayType == 'f') values.push_back(static_cast<T>(read<float>(raw, at)));
        else if (props.arrayType == 'd') values.push_back(static_cast<T>(read<double>(raw, at)));
        else if (props.arrayType == 'l') values.push_back(static_cast<T>(read<int64_t>(raw, at)));
    }
    return values;
}

void checkBinary(std::string_view bytes, const std::string& path) {
    if (bytes.size() < kFirstRecord) return;
    const bool wide = read<uint32_t>(bytes, 23) >= 7500;  // FBX 7.5 has 64-bit record headers
    const size_t header = wide ? 25 : 13;
    // The record lists being read, outermost first: where the next record starts, where they end,
    // the name of the record they belong to, and whether they are inside an animation stack or
    // the stacks' template (Definitions: ObjectType "AnimationStack").
    enum class Inside { Other, Stack, StackTemplate };
    struct List {
        size_t at, end;
        std::string_view owner;
        Inside inside;
    };
    std::vector<List> lists{{kFirstRecord, bytes.size(), {}, Inside::Other}};
    FbxTimes times;
    while (!lists.empty()) {
        const auto [at, end, owner, inside] = lists.back();
        if (end - at < header) {
            lists.pop_back();
            continue;
        }
        const uint64_t recordEnd = wide ? read<uint64_t>(bytes, at) : read<uint32_t>(bytes, at);
        const uint64_t propertyCount = wide ? read<uint64_t>(bytes, at + 8) : read<uint32_t>(bytes, at + 4);
        const uint64_t propertyLength = wide ? read<uint64_t>(bytes, at + 16) : read<uint32_t>(bytes, at + 8);
        const size_t nameAt = at + header;
        const size_t nameLength = static_cast<unsigned char>(bytes[nameAt - 1]);
        if (recordEnd == 0) {  // the null record closes the list
            lists.pop_back();
            continue;
        }
        if (recordEnd > end || recordEnd <= at || nameLength > recordEnd - nameAt ||
            propertyLength > recordEnd - nameAt - nameLength)
            return;  // a record that runs past its list: Assimp refuses the file
        const std::string_view name = bytes.substr(nameAt, nameLength);
        const size_t propsAt = nameAt + nameLength;
        const std::string where = "byte " + number(at) + " (" + std::string(name) + ")";
        const bool keyValues = name == "KeyValueFloat", keyTimes = name == "KeyTime";
        const Properties props = readProperties(bytes.substr(propsAt, static_cast<size_t>(propertyLength)), propertyCount,
                                                keyValues || keyTimes, path, where);
        if (keyValues && !props.array.empty()) checkTravel(arrayValues<double>(props), path, 0, where);
        if (keyTimes && props.arrayType == 'l') times.curves.push_back({0, where, arrayValues<int64_t>(props)});
        if (name == "AnimationStack") times.stacks.push_back({0, where, std::nullopt, std::nullopt});
        // A stack's times: P records in the Properties70 list of the stack read last, or of the
        // template (the last of each counts, as in Assimp's property table).
        if (name == "P" && owner == "Properties70") {
            int64_t t = 0;
            if (inside == Inside::Stack && !times.stacks.empty()) {
                if (stackTime(props, "LocalStart", &t)) times.stacks.back().start = t;
                if (stackTime(props, "LocalStop", &t)) times.stacks.back().stop = t;
            } else if (inside == Inside::StackTemplate) {
                if (stackTime(props, "LocalStart", &t)) times.templateStart = t;
                if (stackTime(props, "LocalStop", &t)) times.templateStop = t;
            }
        }
        const Inside childInside = name == "AnimationStack" ? Inside::Stack
                                   : name == "ObjectType" && props.firstString == "AnimationStack" ? Inside::StackTemplate
                                                                                                  : inside;
        const size_t children = propsAt + static_cast<size_t>(propertyLength);
        lists.back().at = static_cast<size_t>(recordEnd);
        if (children < recordEnd && lists.size() < kMaxDepth)
            lists.push_back({children, static_cast<size_t>(recordEnd), name, childInside});
    }
    checkTimes(times, path);
}

long lineAt(std::string_view text, size_t at) {
    long line = 1;
    for (size_t i = 0; i < at; ++i) line += text[i] == '\n';
    return line;
}

// Line numbers of increasing offsets, counted once (a file with many curves stays linear).
class LineCounter {
public:
    explicit LineCounter(std::string_view text) : text_(text) {}
    long lineOf(size_t at) {
        for (; counted_ < at && counted_ < text_.size(); ++counted_) line_ += text_[counted_] == '\n';
        return line_;
    }

private:
    std::string_view text_;
    size_t counted_ = 0;
    long line_ = 1;
};

// The `a: ...` list of the ASCII array that starts at `at` ("Name: *N {"): its values as text, or
// empty when there is none before the array's closing brace.
std::string_view asciiList(std::string_view text, size_t at) {
    const size_t open = text.find('{', at), close = text.find('}', at);
    if (open == std::string_view::npos || close == std::string_view::npos || close < open) return {};
    const size_t list = text.find("a:", open);
    if (list == std::string_view::npos || list > close) return {};
    return text.substr(list + 2, close - list - 2);
}

// The numbers of an ASCII list, up to the first that is not one (Assimp's to refuse). `T`: double
// (a value beyond a double reads as infinite, Assimp's float; below one as 0) or int64_t.
template <typename T>
std::vector<T> asciiNumbers(std::string_view list) {
    std::vector<T> values;
    const char* p = list.data();
    const char* const stop = list.data() + list.size();
    while (p < stop) {
        while (p < stop && (*p == ',' || *p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
        if (p >= stop) break;
        T v = 0;
        const auto [next, error] = std::from_chars(p, stop, v);
        if (next == p) break;
        if (error == std::errc::result_out_of_range) {
            if constexpr (std::is_floating_point_v<T>) {
                const std::string_view token(p, static_cast<size_t>(next - p));
                const bool tiny = token.find("e-") != std::string_view::npos || token.find("E-") != std::string_view::npos;
                v = tiny ? 0.0 : (*p == '-' ? -HUGE_VAL : HUGE_VAL);
            } else {
                v = *p == '-' ? std::numeric_limits<T>::min() : std::numeric_limits<T>::max();  // beyond kMaxFbxTime
            }
        }
        values.push_back(v);
        p = next;
    }
    return values;
}

// The KTime value of the ASCII P line for `name` in `body` (`P: "LocalStart", "KTime", "Time",
// "",1924423250`), read as Assimp reads it: only with the type "KTime" and an integer fifth field.
std::optional<int64_t> asciiStackTime(std::string_view body, std::string_view name) {
    std::optional<int64_t> value;
    const std::string key = "P: \"" + std::string(name) + "\"";
    for (size_t at = body.find(key); at != std::string_view::npos; at = body.find(key, at + 1)) {  // the last counts
        const size_t end = std::min(body.find('\n', at), body.size());
        std::vector<std::string_view> fields;
        for (size_t from = at + 3; from <= end;) {
            const size_t comma = std::min(body.find(',', from), end);
            std::string_view field = body.substr(from, comma - from);
            while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) field.remove_prefix(1);
            while (!field.empty() && (field.back() == ' ' || field.back() == '\t' || field.back() == '\r')) field.remove_suffix(1);
            fields.push_back(field);
            from = comma + 1;
        }
        if (fields.size() < 5 || fields[1] != "\"KTime\"") continue;
        const std::vector<int64_t> numbers = asciiNumbers<int64_t>(fields[4]);
        if (numbers.size() == 1) value = numbers[0];
    }
    return value;
}

// The braces' body of the block whose header starts at `at` ("Name: ... {"), empty when none.
std::string_view asciiBlock(std::string_view text, size_t at) {
    const size_t open = text.find('{', at);
    if (open == std::string_view::npos) return {};
    size_t close = open + 1;
    for (int depth = 1; close < text.size() && depth > 0; ++close) depth += text[close] == '{' ? 1 : text[close] == '}' ? -1 : 0;
    return text.substr(open, close - open);
}

// Each stack's range: the LocalStart and LocalStop P lines inside its braces, and the stacks'
// template (ObjectType "AnimationStack" in Definitions).
void readAsciiStacks(std::string_view text, FbxTimes* times) {
    const size_t definition = text.find("ObjectType: \"AnimationStack\"");
    if (definition != std::string_view::npos) {
        const std::string_view body = asciiBlock(text, definition);
        times->templateStart = asciiStackTime(body, "LocalStart");
        times->templateStop = asciiStackTime(body, "LocalStop");
    }
    const std::string_view key = "AnimationStack: ";
    LineCounter lines(text);
    for (size_t at = text.find(key); at != std::string_view::npos; at = text.find(key, at + 1)) {
        const std::string_view body = asciiBlock(text, at);
        if (body.empty()) break;
        FbxTimes::Stack stack{lines.lineOf(at), "AnimationStack", std::nullopt, std::nullopt};
        stack.start = asciiStackTime(body, "LocalStart");
        stack.stop = asciiStackTime(body, "LocalStop");
        times->stacks.push_back(std::move(stack));
    }
}

void checkAscii(std::string_view text, const std::string& path) {
    // Every declared array count ("Name: *N {") is at most the file's size (each value takes a byte).
    for (size_t at = text.find(": *"); at != std::string_view::npos; at = text.find(": *", at + 1)) {
        uint64_t count = 0;
        const char* begin = text.data() + at + 3;
        const auto [end, error] = std::from_chars(begin, text.data() + text.size(), count);
        if (end == begin) continue;
        if (error != std::errc() || count > text.size())
            throw InputError(path, lineAt(text, at), "an array of " + std::string(begin, std::min<size_t>(static_cast<size_t>(end - begin), 20)) +
                                                        " values, more than the file's " + number(text.size()) +
                                                        " bytes can hold (a damaged file)");
    }
    const std::string_view values = "KeyValueFloat:";
    LineCounter valueLines(text);
    for (size_t at = text.find(values); at != std::string_view::npos; at = text.find(values, at + 1)) {
        const std::string_view list = asciiList(text, at);
        if (list.data()) checkTravel(asciiNumbers<double>(list), path, valueLines.lineOf(at), "KeyValueFloat");
    }
    FbxTimes times;
    readAsciiStacks(text, &times);
    const std::string_view keys = "KeyTime:";
    LineCounter keyLines(text);
    for (size_t at = text.find(keys); at != std::string_view::npos; at = text.find(keys, at + 1)) {
        const std::string_view list = asciiList(text, at);
        if (list.data()) times.curves.push_back({keyLines.lineOf(at), "KeyTime", asciiNumbers<int64_t>(list)});
    }
    checkTimes(times, path);
}

}  // namespace

void checkFbx(std::string_view bytes, const std::string& path) {
    if (bytes.substr(0, kBinaryMagic.size()) == kBinaryMagic) checkBinary(bytes, path);
    else checkAscii(bytes, path);
}

}  // namespace sdg::assimp
