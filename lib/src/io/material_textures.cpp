#include "sparsedg/io/material_textures.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "sparsedg/core/errors.h"
#include "sparsedg/io/atomic_file.h"

namespace sdg {

namespace {

namespace fs = std::filesystem;

// A texture larger than this is not copied (nor compared): no image of a mesh is that large.
constexpr std::uintmax_t kMaxTextureBytes = std::uintmax_t(1) << 30;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool isTextureKey(const std::string& key) {
    const std::string k = lower(key);
    return k.rfind("map_", 0) == 0 || k == "bump" || k == "disp" || k == "decal" || k == "refl" || k == "norm";
}

bool isNumber(const std::string& token) {
    if (token.empty()) return false;
    char* end = nullptr;
    std::strtod(token.c_str(), &end);
    return end == token.c_str() + token.size();
}

// The whole file, if it is a regular file of at most kMaxTextureBytes.
std::optional<std::string> readBytes(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec) || ec) return std::nullopt;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec || size > kMaxTextureBytes) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) return std::nullopt;
    return bytes;
}

// A name as written, with '\' (written on Windows) read as '/'.
fs::path portable(const std::string& name) {
    std::string s = name;
    std::replace(s.begin(), s.end(), '\\', '/');
    return fs::u8path(s);
}

}  // namespace

std::vector<TextureReference> textureReferences(const std::string& mtlText) {
    std::vector<TextureReference> out;
    std::string material;
    size_t lineStart = 0;
    while (lineStart < mtlText.size()) {
        size_t lineEnd = mtlText.find('\n', lineStart);
        if (lineEnd == std::string::npos) lineEnd = mtlText.size();
        // The line's tokens with their offsets.
        std::vector<std::pair<size_t, std::string>> tokens;
        for (size_t p = lineStart; p < lineEnd;) {
            while (p < lineEnd && isBlank(mtlText[p])) ++p;
            if (p == lineEnd) break;
            const size_t start = p;
            while (p < lineEnd && !isBlank(mtlText[p])) ++p;
            tokens.emplace_back(start, mtlText.substr(start, p - start));
        }
        size_t end = lineEnd;
        while (end > lineStart && isBlank(mtlText[end - 1])) --end;
        if (!tokens.empty() && tokens[0].second[0] != '#') {
            const std::string& key = tokens[0].second;
            if (key == "newmtl") {
                material = tokens.size() > 1 ? mtlText.substr(tokens[1].first, end - tokens[1].first) : std::string();
            } else if (isTextureKey(key)) {
                size_t t = 1;
                // Options: -blendu on, -clamp off, -imfchan r, -type sphere take one word; the
                // others (-s, -o, -t take up to 3, -mm 2, -bm, -boost, -texres 1) numbers.
                while (t < tokens.size() && tokens[t].second.size() > 1 && tokens[t].second[0] == '-' &&
                       std::isalpha(static_cast<unsigned char>(tokens[t].second[1]))) {
                    const std::string option = lower(tokens[t].second);
                    ++t;
                    if (option == "-blendu" || option == "-blendv" || option == "-cc" || option == "-clamp" ||
                        option == "-imfchan" || option == "-type") {
                        if (t < tokens.size()) ++t;
                    } else {
                        for (int n = 0; n < 3 && t + 1 < tokens.size() && isNumber(tokens[t].second); ++n) ++t;
                    }
                }
                if (t < tokens.size()) {
                    const size_t begin = tokens[t].first;
                    out.push_back({material, key, mtlText.substr(begin, end - begin), begin});
                }
            }
        }
        lineStart = lineEnd + 1;
    }
    return out;
}

std::string diffuseTexturePath(const Surface& surface, const std::string& material) {
    std::string path;
    for (const MaterialLibrary& library : surface.materialLibraries) {
        if (library.folder.empty()) continue;
        for (const TextureReference& r : textureReferences(library.text))
            if (r.material == material && lower(r.key) == "map_kd") {
                const fs::path file = portable(r.file);
                path = (file.is_absolute() ? file : fs::u8path(library.folder) / file).lexically_normal().u8string();
            }
    }
    return path;
}

std::string placeFile(const std::string& folder, const std::string& name, const std::string& bytes, bool* wrote) {
    *wrote = false;
    const fs::path relative = fs::u8path(name);
    const fs::path stem = relative.parent_path() / relative.stem();
    const std::string extension = relative.extension().u8string();
    for (int n = 1;; ++n) {
        const fs::path candidate = n == 1 ? relative : fs::u8path(stem.u8string() + "-" + std::to_string(n) + extension);
        const fs::path target = fs::u8path(folder) / candidate;
        std::error_code ec;
        if (fs::exists(target, ec)) {
            if (const auto there = readBytes(target); there && *there == bytes) return candidate.generic_u8string();
            continue;  // another file of that name: never overwritten
        }
        if (ec) throw Error("cannot write " + target.u8string() + ": " + ec.message());
        if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
        writeFileAtomically(target.u8string(), bytes);
        *wrote = true;
        return candidate.generic_u8string();
    }
}

std::string copyTextures(const MaterialLibrary& library, const std::string& folder, std::vector<std::string>* written) {
    std::string text = library.text;
    if (library.folder.empty()) return text;
    const std::vector<TextureReference> references = textureReferences(library.text);
    // Back to front, so that the offsets of the earlier references stay valid as names change.
    for (auto r = references.rbegin(); r != references.rend(); ++r) {
        const fs::path file = portable(r->file);
        if (file.is_absolute() || file.empty()) continue;  // found where it is
        const fs::path normal = file.lexically_normal();
        const bool inside = !normal.empty() && *normal.begin() != ".." && normal.has_filename();
        const std::optional<std::string> bytes = readBytes(fs::u8path(library.folder) / normal);
        if (!bytes) continue;  // not there: the line stays as written
        bool wrote = false;
        const std::string name = placeFile(folder, (inside ? normal : normal.filename()).generic_u8string(), *bytes, &wrote);
        if (wrote && written) written->push_back((fs::u8path(folder) / fs::u8path(name)).u8string());
        if (name != r->file) text.replace(r->begin, r->file.size(), name);
    }
    return text;
}

}  // namespace sdg
