// What an FBX file must not hold before Assimp reads it (see the header).
#include "fbx_check.h"

#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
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

// One array property of a binary record (`at`: its type code). Returns the bytes it takes, 0 when
// it runs past the properties (left to Assimp). Refuses a count its bytes cannot hold; with
// `values`, inflates a KeyValueFloat array into it.
size_t arrayProperty(std::string_view props, size_t at, const std::string& path, const std::string& where,
                     std::vector<double>* values) {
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
    if (values && (type == 'f' || type == 'd') && (encoding == 0 || encoding == 1)) {
        std::string raw(static_cast<size_t>(bytes), '\0');
        const char* data = props.data() + at + 13;
        if (encoding == 1) {
            uLongf length = static_cast<uLongf>(bytes);
            if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &length, reinterpret_cast<const Bytef*>(data),
                           static_cast<uLong>(stored)) != Z_OK ||
                length != bytes)
                return 13 + stored;  // not a zlib stream of that size: Assimp refuses it
        } else {
            std::memcpy(raw.data(), data, static_cast<size_t>(bytes));
        }
        for (uint64_t i = 0; i < count; ++i)
            values->push_back(type == 'f' ? read<float>(raw, i * 4) : read<double>(raw, i * 8));
    }
    return 13 + stored;
}

// The properties of one record: each array's count checked, a KeyValueFloat's travel too.
void checkProperties(std::string_view props, uint64_t propertyCount, bool keyValues, const std::string& path,
                     const std::string& where) {
    size_t at = 0;
    for (uint64_t p = 0; p < propertyCount && at < props.size(); ++p) {
        size_t length = 0;
        switch (props[at]) {
            case 'Y': length = 3; break;
            case 'C': length = 2; break;
            case 'I': case 'F': length = 5; break;
            case 'D': case 'L': length = 9; break;
            case 'S': case 'R':
                if (props.size() - at < 5) return;
                length = 5 + static_cast<size_t>(read<uint32_t>(props, at + 1));
                break;
            case 'f': case 'd': case 'l': case 'i': case 'b': {
                std::vector<double> values;
                length = arrayProperty(props, at, path, where, keyValues && p == 0 ? &values : nullptr);
                if (!values.empty()) checkTravel(values, path, 0, where);
                break;
            }
            default: return;  // not a property type: Assimp's to refuse
        }
        if (length == 0 || length > props.size() - at) return;
        at += length;
    }
}

void checkBinary(std::string_view bytes, const std::string& path) {
    if (bytes.size() < kFirstRecord) return;
    const bool wide = read<uint32_t>(bytes, 23) >= 7500;  // FBX 7.5 has 64-bit record headers
    const size_t header = wide ? 25 : 13;
    // The record lists being read, outermost first: where the next record starts, where they end.
    std::vector<std::pair<size_t, size_t>> lists{{kFirstRecord, bytes.size()}};
    while (!lists.empty()) {
        const auto [at, end] = lists.back();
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
        checkProperties(bytes.substr(propsAt, static_cast<size_t>(propertyLength)), propertyCount,
                        name == "KeyValueFloat", path, "byte " + number(at) + " (" + std::string(name) + ")");
        const size_t children = propsAt + static_cast<size_t>(propertyLength);
        lists.back().first = static_cast<size_t>(recordEnd);
        if (children < recordEnd && lists.size() < kMaxDepth) lists.emplace_back(children, static_cast<size_t>(recordEnd));
    }
}

long lineAt(std::string_view text, size_t at) {
    long line = 1;
    for (size_t i = 0; i < at; ++i) line += text[i] == '\n';
    return line;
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
    const std::string_view key = "KeyValueFloat:";
    for (size_t at = text.find(key); at != std::string_view::npos; at = text.find(key, at + 1)) {
        const size_t open = text.find('{', at), close = text.find('}', at);
        if (open == std::string_view::npos || close == std::string_view::npos || close < open) continue;
        const size_t list = text.find("a:", open);
        if (list == std::string_view::npos || list > close) continue;
        std::vector<double> values;
        const char* p = text.data() + list + 2;
        const char* const stop = text.data() + close;
        while (p < stop) {
            while (p < stop && (*p == ',' || *p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
            if (p >= stop) break;
            double v = 0;
            const auto [next, error] = std::from_chars(p, stop, v);
            if (next == p) break;  // not a number: Assimp's to refuse
            if (error == std::errc::result_out_of_range) {
                // Beyond a double: infinite (Assimp reads it as an infinite float), or 0 for a
                // negative exponent.
                const std::string_view token(p, static_cast<size_t>(next - p));
                const bool tiny = token.find("e-") != std::string_view::npos || token.find("E-") != std::string_view::npos;
                v = tiny ? 0.0 : (*p == '-' ? -HUGE_VAL : HUGE_VAL);
            }
            values.push_back(v);
            p = next;
        }
        checkTravel(values, path, lineAt(text, at), "KeyValueFloat");
    }
}

}  // namespace

void checkFbx(std::string_view bytes, const std::string& path) {
    if (bytes.substr(0, kBinaryMagic.size()) == kBinaryMagic) checkBinary(bytes, path);
    else checkAscii(bytes, path);
}

}  // namespace sdg::assimp
