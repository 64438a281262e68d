#include "crevasse/surface/fileIO.hpp"

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace crevasse {

namespace {

std::string reason() { return std::strerror(errno); }

// Named temporaries of this process, removed by the signal handler. Plain arrays: the
// handler may only use async-signal-safe calls.
constexpr int kMaxNamed = 32;
char namedTemporary[kMaxNamed][PATH_MAX];
volatile std::sig_atomic_t namedInUse[kMaxNamed];

extern "C" void removeTemporariesAndDie(int sig) {
    for (int i = 0; i < kMaxNamed; ++i)
        if (namedInUse[i]) ::unlink(namedTemporary[i]);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

// Installs the handler for SIGINT and SIGTERM once, unless the program has its own
// (a solver's): then its handler stays and only the unnamed temporaries are safe.
void installHandler() {
    static bool installed = false;
    if (installed) return;
    installed = true;
    for (int sig : {SIGINT, SIGTERM}) {
        struct sigaction current {};
        if (::sigaction(sig, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
        struct sigaction action {};
        action.sa_handler = removeTemporariesAndDie;
        sigemptyset(&action.sa_mask);
        ::sigaction(sig, &action, nullptr);
    }
}

int registerNamed(const std::string& path) {
    if (path.size() >= PATH_MAX) return -1;
    for (int i = 0; i < kMaxNamed; ++i)
        if (!namedInUse[i]) {
            std::memcpy(namedTemporary[i], path.c_str(), path.size() + 1);
            namedInUse[i] = 1;
            return i;
        }
    return -1;
}

void unregisterNamed(int slot) {
    if (slot >= 0) namedInUse[slot] = 0;
}

// SIGINT and SIGTERM held back for the life of the object.
class SignalsHeld {
public:
    SignalsHeld() {
        sigset_t set;
        sigemptyset(&set);
        sigaddset(&set, SIGINT);
        sigaddset(&set, SIGTERM);
        ::sigprocmask(SIG_BLOCK, &set, &previous_);
    }
    ~SignalsHeld() { ::sigprocmask(SIG_SETMASK, &previous_, nullptr); }

private:
    sigset_t previous_;
};

std::string folderOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

std::string baseNameOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string temporaryName(const std::string& path) { return path + ".tmp" + std::to_string(::getpid()); }

// Removes "<target>.tmp<pid>" left by processes that no longer run (killed with SIGKILL
// between naming and renaming, or on a file system without O_TMPFILE).
void removeStaleTemporaries(const std::string& path) {
    const std::string folder = folderOf(path), prefix = baseNameOf(path) + ".tmp";
    DIR* dir = ::opendir(folder.c_str());
    if (!dir) return;
    while (const dirent* entry = ::readdir(dir)) {
        const std::string name = entry->d_name;
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        const long pid = std::strtol(digits.c_str(), nullptr, 10);
        if (pid <= 0 || pid == ::getpid()) continue;
        if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH) ::unlink((folder + "/" + name).c_str());
    }
    ::closedir(dir);
}

struct Temporary {
    std::string target;
    std::string named;  // empty while unnamed (O_TMPFILE)
    int fd = -1;
    int slot = -1;
};

void discard(Temporary& t) {
    if (t.fd >= 0) ::close(t.fd);
    t.fd = -1;
    if (!t.named.empty()) ::unlink(t.named.c_str());
    unregisterNamed(t.slot);
    t.slot = -1;
}

[[noreturn]] void failWriting(std::vector<Temporary>& temporaries, const std::string& path, const std::string& what) {
    for (Temporary& t : temporaries) discard(t);
    throw FileIOError(path + ": " + what);
}

}  // namespace

std::string readFileBytes(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw FileIOError(path + ": cannot open for reading: " + reason());
    struct stat info {};
    if (::fstat(fd, &info) != 0) {
        const std::string why = reason();
        ::close(fd);
        throw FileIOError(path + ": cannot read: " + why);
    }
    if (S_ISDIR(info.st_mode)) {
        ::close(fd);
        throw FileIOError(path + ": is a folder, not a file");
    }
    std::string bytes;
    if (S_ISREG(info.st_mode) && info.st_size > 0) bytes.reserve(std::size_t(info.st_size));
    char buffer[1 << 16];
    while (true) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string why = reason();
            ::close(fd);
            throw FileIOError(path + ": read error: " + why);
        }
        bytes.append(buffer, std::size_t(n));
    }
    ::close(fd);
    return bytes;
}

void writeFilesTogether(const std::vector<PendingFile>& files) {
    installHandler();
    std::vector<Temporary> temporaries;
    temporaries.reserve(files.size());
    for (const PendingFile& file : files) {
        const std::string& path = file.path;
        if (path.empty()) failWriting(temporaries, "<empty file name>", "cannot write");
        struct stat info {};
        if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
            failWriting(temporaries, path, "is a folder, cannot write a file there");
        removeStaleTemporaries(path);
        Temporary t;
        t.target = path;
        t.fd = ::open(folderOf(path).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
        if (t.fd < 0 && (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL)) {
            // No O_TMPFILE here: a named temporary, removed on SIGINT/SIGTERM.
            t.named = temporaryName(path);
            t.slot = registerNamed(t.named);
            t.fd = ::open(t.named.c_str(), O_CREAT | O_TRUNC | O_WRONLY | O_CLOEXEC, 0666);
            if (t.fd < 0) t.named.clear();
        }
        if (t.fd < 0) {
            const std::string why = reason();
            unregisterNamed(t.slot);
            failWriting(temporaries, path, "cannot open for writing: " + why);
        }
        temporaries.push_back(t);
        Temporary& mine = temporaries.back();
        const char* data = file.bytes.data();
        std::size_t left = file.bytes.size();
        while (left > 0) {
            const ssize_t n = ::write(mine.fd, data, left);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) failWriting(temporaries, path, "write failed: " + (n < 0 ? reason() : std::string("no progress")));
            data += n;
            left -= std::size_t(n);
        }
        if (::fsync(mine.fd) != 0 && errno != EINVAL) failWriting(temporaries, path, "write failed: " + reason());
    }
    // Every temporary is complete: name and rename them with SIGINT/SIGTERM held back.
    SignalsHeld held;
    for (std::size_t i = 0; i < temporaries.size(); ++i) {
        Temporary& t = temporaries[i];
        if (t.named.empty()) {
            const std::string name = temporaryName(t.target);
            ::unlink(name.c_str());
            t.slot = registerNamed(name);
            const std::string fdPath = "/proc/self/fd/" + std::to_string(t.fd);
            if (::linkat(AT_FDCWD, fdPath.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) != 0) {
                // No /proc to name the unnamed file by: write the bytes once more, to a named one.
                const int fd = ::open(name.c_str(), O_CREAT | O_TRUNC | O_WRONLY | O_CLOEXEC, 0666);
                if (fd < 0) failWriting(temporaries, t.target, "cannot give the written file its name: " + reason());
                ::close(t.fd);
                t.fd = fd;
                t.named = name;
                const std::string& bytes = files[i].bytes;
                for (std::size_t done = 0; done < bytes.size();) {
                    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
                    if (n < 0 && errno == EINTR) continue;
                    if (n <= 0) failWriting(temporaries, t.target, "write failed: " + reason());
                    done += std::size_t(n);
                }
                if (::fsync(fd) != 0 && errno != EINVAL) failWriting(temporaries, t.target, "write failed: " + reason());
            }
            t.named = name;
        }
        if (::rename(t.named.c_str(), t.target.c_str()) != 0)
            failWriting(temporaries, t.target, "cannot rename the written file into place: " + reason());
        t.named.clear();
        ::close(t.fd);
        t.fd = -1;
        unregisterNamed(t.slot);
        t.slot = -1;
    }
}

void writeFileAtomically(const std::string& path, const std::string& bytes) { writeFilesTogether({{path, bytes}}); }

namespace {

std::string normalisedAbsolute(const std::string& path) {
    std::string full = path;
    if (full.empty() || full[0] != '/') {
        char cwd[PATH_MAX];
        if (::getcwd(cwd, sizeof cwd)) full = std::string(cwd) + "/" + full;
    }
    // Resolve the folder if it exists (symbolic links, ".."), keep the last name.
    const std::string folder = folderOf(full), name = baseNameOf(full);
    char resolved[PATH_MAX];
    if (::realpath(folder.c_str(), resolved)) return std::string(resolved) + "/" + name;
    return full;
}

}  // namespace

bool sameFile(const std::string& a, const std::string& b) {
    struct stat sa {}, sb {};
    if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    return normalisedAbsolute(a) == normalisedAbsolute(b);
}

}  // namespace crevasse
