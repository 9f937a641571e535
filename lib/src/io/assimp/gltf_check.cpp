// The glTF pre-check (see the header): a small JSON reader that finds the top-level "skins".
#include "gltf_check.h"

#include <cstdint>
#include <cstring>

#include "sparsedg/core/errors.h"

namespace sdg::assimp {

namespace {

// Reads just enough JSON to walk the document: strings (escapes skipped over), nested objects
// and arrays (at most kDepth deep), and scalars. Any malformation sets `ok` false.
class JsonScanner {
public:
    explicit JsonScanner(std::string_view text) : s_(text) {}
    bool ok() const { return ok_; }

    void space() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    }
    bool take(char c) {
        space();
        if (i_ < s_.size() && s_[i_] == c) {
            ++i_;
            return true;
        }
        return false;
    }
    bool peek(char c) {
        space();
        return i_ < s_.size() && s_[i_] == c;
    }
    std::string string() {
        std::string out;
        if (!take('"')) return fail(), out;
        while (i_ < s_.size() && s_[i_] != '"') {
            if (s_[i_] == '\\') ++i_;  // the escaped character is kept as it is: keys here are plain
            if (i_ < s_.size()) out += s_[i_++];
        }
        if (i_ >= s_.size()) return fail(), out;
        ++i_;
        return out;
    }
    void value(int depth = 0) {
        if (!ok_ || depth > kDepth) return fail();
        space();
        if (i_ >= s_.size()) return fail();
        if (s_[i_] == '"') {
            string();
        } else if (s_[i_] == '{') {
            members([&](const std::string&) { value(depth + 1); });
        } else if (s_[i_] == '[') {
            elements([&](int) { value(depth + 1); });
        } else {
            const size_t start = i_;
            while (i_ < s_.size() && std::strchr(",}] \t\r\n", s_[i_]) == nullptr) ++i_;
            if (i_ == start) fail();
        }
    }
    // Calls each(key) with the scanner on the member's value, which each must read.
    template <class F>
    void members(F each) {
        if (!take('{')) return fail();
        if (take('}')) return;
        do {
            const std::string key = string();
            if (!ok_ || !take(':')) return fail();
            each(key);
            if (!ok_) return;
        } while (take(','));
        if (!take('}')) fail();
    }
    template <class F>
    void elements(F each) {
        if (!take('[')) return fail();
        if (take(']')) return;
        int index = 0;
        do {
            each(index++);
            if (!ok_) return;
        } while (take(','));
        if (!take(']')) fail();
    }

private:
    static constexpr int kDepth = 64;
    void fail() { ok_ = false; }
    std::string_view s_;
    size_t i_ = 0;
    bool ok_ = true;
};

uint32_t littleEndian32(std::string_view bytes, size_t at) {
    uint32_t v = 0;
    for (int b = 3; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<size_t>(b)]);
    return v;
}

}  // namespace

void checkGltf(std::string_view bytes, const std::string& path) {
    std::string_view json = bytes;
    if (bytes.size() >= 20 && bytes.substr(0, 4) == "glTF") {  // binary: header, then the JSON chunk
        // Assimp allocates what the header and the chunk declare before it reads them (a fuzzed
        // chunk length of 2.7e9: 2.7 GB asked for), so lengths the file cannot hold are refused.
        const uint32_t total = littleEndian32(bytes, 8), length = littleEndian32(bytes, 12);
        if (total > bytes.size())
            throw InputError(path, 0, "the glb header declares " + std::to_string(total) + " bytes, the file holds " +
                                          std::to_string(bytes.size()) + " (a damaged or cut file)");
        if (length > bytes.size() - 20)
            throw InputError(path, 0, "the glb's first chunk declares " + std::to_string(length) + " bytes, the file holds " +
                                          std::to_string(bytes.size() - 20) + " after it (a damaged or cut file)");
        if (bytes.substr(16, 4) != "JSON") return;  // Assimp refuses it
        json = bytes.substr(20, length);
    }
    JsonScanner scan(json);
    int skinWithout = -1;
    scan.members([&](const std::string& key) {
        if (key != "skins" || !scan.peek('[')) return scan.value();
        scan.elements([&](int skin) {
            if (!scan.peek('{')) return scan.value();
            bool inverseBind = false;
            scan.members([&](const std::string& member) {
                inverseBind = inverseBind || member == "inverseBindMatrices";
                scan.value();
            });
            if (scan.ok() && !inverseBind && skinWithout < 0) skinWithout = skin;
        });
    });
    if (scan.ok() && skinWithout >= 0)
        throw InputError(path, 0, "glTF skin " + std::to_string(skinWithout) +
                                      " has no inverseBindMatrices, which Assimp 5.2 cannot read (it crashes); export the "
                                      "skin with its inverse bind matrices (Blender's glTF exporter writes them)");
}

}  // namespace sdg::assimp
