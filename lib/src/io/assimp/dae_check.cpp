// The Collada pre-check (see the header): counts and strides against the file's size, and XML's
// characters.
#include "dae_check.h"

#include <algorithm>
#include <string>

#include "sparsedg/core/errors.h"

namespace sdg::assimp {

void checkDae(std::string_view text, const std::string& path) {
    // And it is XML: UTF-8 text without control characters but tab, line feed and carriage
    // return (XML 1.0's characters). Damaged bytes inside a number list (0xff in a <p>) made the
    // same parser allocate 3.3 GB.
    for (size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        size_t length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
        bool valid = length > 0 && i + length <= text.size() && (c >= 0x20 || c == '\t' || c == '\n' || c == '\r');
        for (size_t k = 1; valid && k < length; ++k) valid = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
        if (!valid) {
            const long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(i), '\n'));
            throw InputError(path, line, "not XML text: byte " + std::to_string(i) + " is not a character of a Collada file (a damaged file)");
        }
        i += length;
    }
    for (const std::string_view key : {std::string_view("count="), std::string_view("stride=")}) {
        for (size_t at = text.find(key); at != std::string_view::npos; at = text.find(key, at + 1)) {
            size_t p = at + key.size();
            if (p >= text.size() || (text[p] != '"' && text[p] != '\'')) continue;
            ++p;
            while (p < text.size() && (text[p] == ' ' || text[p] == '\t')) ++p;
            // Digits only, compared before anything is converted: no overflow, no cast.
            size_t end = p;
            while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
            const std::string_view digits = text.substr(p, end - p);
            const std::string limit = std::to_string(text.size());
            const size_t significant = std::min(digits.find_first_not_of('0'), digits.size());
            const std::string_view value = digits.substr(significant);
            if (value.size() > limit.size() || (value.size() == limit.size() && value > limit)) {
                const long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
                throw InputError(path, line, "a Collada " + std::string(key.substr(0, key.size() - 1)) + " of " +
                                                 std::string(value.substr(0, 20)) + (value.size() > 20 ? "..." : "") +
                                                 " is more than the file's " + limit + " bytes can hold (a damaged file)");
            }
        }
    }
}

}  // namespace sdg::assimp
