// Reading and writing whole files safely; shared by every reader and writer of the
// geometry side (meshes, crack sets, the tracker state, dictionaries, point lists).
//
// readFileBytes: the whole file; a folder, a missing or unreadable file is a FileIOError
// "<path>: <why>" with the system's reason (strerror).
//
// writeFileAtomically / writeFilesTogether: a target is either left as it was or replaced
// by the complete new content, never half-written:
//   - the bytes go to an unnamed temporary file in the target's folder (Linux O_TMPFILE;
//     where the file system lacks it, a file "<target>.tmp<pid>"), are flushed to disk
//     (fsync) and only then get a name and are renamed over the target;
//   - SIGINT and SIGTERM are held back while names are given and renamed, and a handler
//     removes any named temporary of this process before the signal ends it;
//   - a SIGKILL cannot leave a named temporary behind except in the moment between
//     naming and renaming; temporaries "<target>.tmp<pid>" of processes that no longer
//     run are removed by the next write of the same target.
// writeFilesTogether writes every temporary first and renames them in the given order
// only when all are complete (a failure leaves every target as it was).
//
// sameFile: whether two paths name the same file (the same inode if the first exists,
// else the same normalised absolute path): used to refuse an output over an input.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace crevasse {

struct FileIOError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::string readFileBytes(const std::string& path);

void writeFileAtomically(const std::string& path, const std::string& bytes);

struct PendingFile {
    std::string path;
    std::string bytes;
};
void writeFilesTogether(const std::vector<PendingFile>& files);

bool sameFile(const std::string& a, const std::string& b);

}  // namespace crevasse
