#pragma once
// Internal to the io layer: the locale-independent text helpers of the strict readers (the frame
// parsers obj_file.cpp, off_file.cpp and ply_file.cpp, the OBJ reading the surface too).
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace sdg::text {

// ---------------------------------------------------------------------------------------------
// Small text helpers. Everything is locale-independent (from_chars/to_chars): the Qt app calls
// setlocale(), and a "0,5" in a German locale must never change what a frame file means.

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Fills `tokens` (cleared first) with the whitespace-separated tokens of `line`. The caller keeps
// the vector across lines, so the hot loops do not allocate once its capacity suffices.
inline void splitTokens(std::string_view line, std::vector<std::string_view>& tokens) {
    tokens.clear();
    const char* p = line.data();
    const char* const end = p + line.size();
    while (p < end) {
        while (p < end && isSpace(*p)) ++p;
        const char* start = p;
        while (p < end && !isSpace(*p)) ++p;
        if (p > start) tokens.emplace_back(start, static_cast<size_t>(p - start));
    }
}

// The line without its comment (from '#' to the end), as every reader here treats comments.
inline std::string_view withoutComment(std::string_view line) {
    const size_t hash = line.find('#');
    return hash == std::string_view::npos ? line : line.substr(0, hash);
}

inline std::vector<std::string_view> splitTokens(std::string_view line) {
    std::vector<std::string_view> tokens;
    splitTokens(line, tokens);
    return tokens;
}

// Splits text into lines (LF or CRLF; a trailing CR is whitespace), skipping a UTF-8 BOM.
class LineReader {
public:
    explicit LineReader(std::string_view text, bool skipBom = true) : text_(text) {
        if (skipBom && text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    }
    bool next(std::string_view& line) {
        if (pos_ >= text_.size()) return false;
        size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) end = text_.size();
        line = text_.substr(pos_, end - pos_);
        pos_ = end < text_.size() ? end + 1 : end;  // a last line without a newline ends the text
        ++number_;
        return true;
    }
    long number() const { return number_; }
    size_t position() const { return pos_; }

private:
    std::string_view text_;
    size_t pos_ = 0;
    long number_ = 0;
};

inline std::string quoted(std::string_view token) {
    // Keep messages short and printable even for binary junk.
    std::string out = "'";
    for (char c : token.substr(0, 40)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    if (token.size() > 40) out += "...";
    return out + "'";
}

// A finite double; NaN, Inf, overflow and trailing characters are rejected.
inline bool parseDouble(std::string_view token, double& value) {
    if (!token.empty() && token[0] == '+') token.remove_prefix(1);
    if (token.empty() || token[0] == '+') return false;
    auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && ptr == token.data() + token.size() && std::isfinite(value);
}

template <typename Int>
bool parseInt(std::string_view token, Int& value) {
    if (!token.empty() && token[0] == '+') token.remove_prefix(1);
    if (token.empty() || token[0] == '+') return false;
    auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && ptr == token.data() + token.size();
}

}  // namespace sdg::text
