#include "sparsedg/io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

#include "sparsedg/core/errors.h"

namespace sdg {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
    throw Error("cannot write " + path + ": " + what + (err ? std::string(": ") + std::strerror(err) : std::string()));
}

fs::path folderOf(const std::string& path) {
    const fs::path target(path);
    return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

// fsync through a fresh descriptor; returns errno, 0 on success.
int syncPath(const std::string& path, int flags) {
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    if (fd < 0) return errno;
    const int rc = ::fsync(fd);
    const int err = rc == 0 ? 0 : errno;
    ::close(fd);
    return err;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
    const fs::path target(path_);
    if (target.filename().empty()) fail(path_, "not a file name", 0);
    // Same folder, so that the rename stays on one file system and is atomic.
    static std::atomic<unsigned> counter{0};
    const fs::path folder = folderOf(path_);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const fs::path candidate = folder / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                                             std::to_string(counter++));
        const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0) {
            if (errno == EEXIST) continue;
            fail(path_, "cannot create a temporary file in " + folder.string(), errno);
        }
        // Keep the permissions of a file being replaced (the new file got the umask default).
        struct stat st {};
        if (::stat(path_.c_str(), &st) == 0 && S_ISREG(st.st_mode)) (void)::fchmod(fd, st.st_mode & 07777);
        ::close(fd);
        temporary_ = candidate.string();
        return;
    }
    fail(path_, "no free temporary file name in " + folder.string(), 0);
}

AtomicFile::~AtomicFile() {
    if (!committed_) ::unlink(temporary_.c_str());
}

void AtomicFile::commit() {
    if (committed_) return;
    if (const int err = syncPath(temporary_, O_RDONLY)) fail(path_, "fsync failed", err);
    if (::rename(temporary_.c_str(), path_.c_str()) != 0) fail(path_, "rename failed", errno);
    committed_ = true;
    // Make the rename itself durable; failure here is not worth an error (the data is written).
    (void)syncPath(folderOf(path_).string(), O_RDONLY | O_DIRECTORY);
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
    AtomicFile file(path);
    const int fd = ::open(file.temporaryPath().c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) fail(path, "cannot open the temporary file", errno);
    const char* data = contents.data();
    size_t left = contents.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            ::close(fd);
            fail(path, "write failed", err);
        }
        data += n;
        left -= static_cast<size_t>(n);
    }
    if (::close(fd) != 0) fail(path, "close failed", errno);
    file.commit();
}

}  // namespace sdg
