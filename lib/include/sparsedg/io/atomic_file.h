#pragma once
// The one way the core writes a file: to a hidden temporary sibling in the target's folder, fsync,
// then rename over the target (and fsync the folder). A failed or interrupted write never leaves a
// partial or damaged target behind, and an existing target is replaced in one step.
#include <string>

namespace sdg {

// A write in progress. Write the data to temporaryPath() (any writer: bytes, HDF5, ...), then
// call commit(). Without commit() (an exception on the way), the destructor removes the
// temporary file and the target is untouched.
class AtomicFile {
public:
    // Creates the temporary sibling ".<name>.tmp-<pid>-<n>" (hidden: frame lists skip it), with
    // the permissions of the file it will replace. Throws Error naming `path`.
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::string& path() const { return path_; }
    const std::string& temporaryPath() const { return temporary_; }
    // fsync the temporary file, rename it over path(), fsync the folder. Throws Error naming path().
    void commit();

private:
    std::string path_;
    std::string temporary_;
    bool committed_ = false;
};

// Writes `contents` to `path` through an AtomicFile.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace sdg
