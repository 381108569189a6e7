// Every file lfrc writes is written whole or not at all: to a temporary file beside the target,
// checked, then renamed over it, so a failure (a missing directory, a full disk, a library's error)
// leaves the old file untouched and is an error, never a half file reported as written.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace lfrc::realize {

// `write` writes the file at the path it is given (a temporary one with the same extension);
// `check`, if given, reads it back and throws if it is not right. Throws InputError (naming `path`
// and the reason) when the file cannot be written; the temporary file is removed then. A target that
// exists and is not a regular file (/dev/null, a pipe) is written directly.
void writeThroughTemporary(const std::string& path, const std::function<void(const std::string&)>& write,
                           const std::function<void(const std::string&)>& check = nullptr);

// Bytes written atomically as above.
void writeFileAtomically(const std::string& path, const std::string& bytes);

// Before any work: the output paths of one command are distinct (two outputs to one file would leave
// only the last); `paths` holds (option, path) pairs, empty paths are skipped.
void checkDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& paths);

}  // namespace lfrc::realize
