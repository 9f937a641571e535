#include "sparsedg/io/importer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "sparsedg/core/errors.h"

namespace sdg {

namespace fs = std::filesystem;

namespace {

bool lists(const Importer& importer, const std::string& extension) {
    return !extension.empty() &&
           std::find(importer.extensions.begin(), importer.extensions.end(), extension) != importer.extensions.end();
}

bool isFolder(const std::string& path) {
    std::error_code ec;
    return fs::is_directory(fs::u8path(path), ec);
}

std::string joined(const std::vector<std::string>& items, const std::string& separator, const std::string& prefix = {}) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) out += (i ? separator : std::string()) + prefix + items[i];
    return out;
}

}  // namespace

std::string lowerCaseExtension(const std::string& path) {
    std::string ext = fs::u8path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

ImporterRegistry& ImporterRegistry::global() {
    static ImporterRegistry registry;
    return registry;
}

void ImporterRegistry::add(Importer importer) {
    if (importer.name.empty() || !importer.canRead || !importer.read)
        throw ParameterError("an importer needs a name, canRead and read");
    importers_.push_back(std::move(importer));
}

std::optional<Importer> ImporterRegistry::find(const std::string& path) const {
    const bool folder = isFolder(path);
    const std::string extension = lowerCaseExtension(path);
    for (const Importer& importer : importers_) {
        const bool candidate = folder ? importer.readsFolders : lists(importer, extension);
        if (candidate && importer.canRead(path)) return importer;
    }
    return std::nullopt;
}

bool ImporterRegistry::hasExtension(const std::string& path) const {
    const std::string extension = lowerCaseExtension(path);
    return std::any_of(importers_.begin(), importers_.end(), [&](const Importer& i) { return lists(i, extension); });
}

std::string ImporterRegistry::sequencePath(const std::string& path) const {
    if (isFolder(path)) return path;
    const std::optional<Importer> importer = find(path);
    if (importer && importer->readsFolders) {
        const fs::path parent = fs::u8path(path).parent_path();
        return parent.empty() ? std::string(".") : parent.u8string();
    }
    return path;
}

namespace {

MeshSequence readWith(const Importer& importer, const std::string& path, const ImportOptions& options, const ProgressCallback& progress) {
    if (!importer.readsScenes && (!options.mesh.empty() || !options.animation.empty()))
        throw ParameterError(path + ": a mesh or animation name chooses within a scene file (FBX, glTF, Collada); this is read as " +
                             importer.name);
    if (!(options.framesPerSecond >= 0.0) || !std::isfinite(options.framesPerSecond))
        throw ParameterError("frames per second must be positive, got " + std::to_string(options.framesPerSecond));
    MeshSequence sequence = importer.read(path, options, progress);
    if (sequence.framesPerSecond <= 0.0) sequence.framesPerSecond = options.framesPerSecond;
    return sequence;
}

}  // namespace

MeshSequence ImporterRegistry::loadSequence(const std::string& path, const ProgressCallback& progress, const ImportOptions& options) const {
    const bool folder = isFolder(path);
    if (folder) {
        for (const Importer& importer : importers_)
            if (importer.readsFolders && importer.canRead(path)) return readWith(importer, path, options, progress);
        throw InputError(path, 0, "no importer reads this folder");
    }
    std::error_code ec;
    if (!fs::exists(fs::u8path(path), ec)) throw InputError(path, 0, "no such file or folder");
    const std::optional<Importer> importer = find(path);
    if (importer) return readWith(*importer, importer->readsFolders ? sequencePath(path) : path, options, progress);
    const std::string supported = joined(supportedExtensions(), ", ");
    const std::string extension = lowerCaseExtension(path);
    for (const Importer& candidate : importers_)
        if (lists(candidate, extension))
            throw InputError(path, 0, "not a file the " + candidate.name + " importer reads (its content does not match)");
    throw InputError(path, 0, "expected a folder of frames or an animation file (" + supported + ")");
}

std::vector<std::string> ImporterRegistry::supportedExtensions() const {
    std::vector<std::string> all;
    for (const Importer& importer : importers_)
        for (const std::string& e : importer.extensions)
            if (std::find(all.begin(), all.end(), e) == all.end()) all.push_back(e);
    return all;
}

std::string ImporterRegistry::fileDialogFilter(const std::string& allLabel) const {
    std::string filter = allLabel + " (" + joined(supportedExtensions(), " ", "*") + ")";
    for (const Importer& importer : importers_)
        if (!importer.extensions.empty()) filter += ";;" + importer.name + " (" + joined(importer.extensions, " ", "*") + ")";
    return filter;
}

MeshSequence loadSequence(const std::string& path, const ProgressCallback& progress, const ImportOptions& options) {
    return ImporterRegistry::global().loadSequence(path, progress, options);
}

}  // namespace sdg
