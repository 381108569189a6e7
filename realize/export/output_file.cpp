#include "lfrc/realize/export/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lfrc/cas/error.hpp"

namespace lfrc::realize {

namespace fs = std::filesystem;

namespace {
std::string reason() { return std::strerror(errno); }

// A new empty file in `directory`, named .lfrc-XXXXXX-NAME (the extension kept for the writers that
// choose their format by it), with the permissions a new file gets from the umask.
std::string temporaryIn(const fs::path& directory, const std::string& path) {
    const fs::path target(path);
    const std::string suffix = "-" + target.filename().string();
    std::string name = (directory / (".lfrc-XXXXXX" + suffix)).string();
    const int fd = mkstemps(name.data(), static_cast<int>(suffix.size()));
    if (fd < 0) throw InputError("cannot write '" + path + "': " + reason());
    const mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    close(fd);
    return name;
}

bool existsAsSpecialFile(const std::string& path) {
    std::error_code error;
    const auto status = fs::status(path, error);
    return !error && fs::exists(status) && !fs::is_regular_file(status);
}
}  // namespace

void writeThroughTemporary(const std::string& path, const std::function<void(const std::string&)>& write,
                           const std::function<void(const std::string&)>& check) {
    if (path.empty()) throw InputError("an output file name is empty");
    // A device or a pipe (/dev/null, /dev/stdout) is not replaced: the file is made and checked in
    // the temporary directory, then its bytes are copied there.
    const bool special = existsAsSpecialFile(path);
    if (special && fs::is_directory(path)) throw InputError("cannot write '" + path + "': it is a directory");
    const fs::path target(path);
    const std::string temporary = temporaryIn(special                    ? fs::temp_directory_path()
                                              : target.has_parent_path() ? target.parent_path()
                                                                         : ".",
                                              path);
    try {
        write(temporary);
        std::error_code error;
        if (fs::file_size(temporary, error) == 0 || error)
            throw InputError("cannot write '" + path + "': nothing was written (" +
                             (error ? error.message() : std::string("an empty file")) + ")");
        if (check) check(temporary);
        if (special) {
            std::ifstream in(temporary, std::ios::binary);
            std::ofstream out(path, std::ios::binary);
            out << in.rdbuf();
            out.close();
            if (!out) throw InputError("cannot write '" + path + "': " + reason());
            fs::remove(temporary, error);
            return;
        }
        fs::rename(temporary, path, error);
        if (error) throw InputError("cannot write '" + path + "': " + error.message());
    } catch (...) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw;
    }
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
    writeThroughTemporary(path, [&](const std::string& file) {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();  // flushes: a full disk shows here
        if (!out) throw InputError("cannot write '" + path + "': " + reason());
        std::error_code error;
        if (fs::file_size(file, error) != bytes.size() || error)
            throw InputError("cannot write '" + path + "': only part of it was written");
    });
}

void checkDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& paths) {
    std::vector<std::pair<fs::path, std::string>> seen;
    for (const auto& [option, path] : paths) {
        if (path.empty()) continue;
        std::error_code error;
        fs::path canonical = fs::weakly_canonical(fs::absolute(path), error);
        if (error) canonical = fs::absolute(path).lexically_normal();
        for (const auto& [earlier, earlierOption] : seen)
            if (earlier == canonical)
                throw InputError(option + " '" + path + "' is the file of " + earlierOption +
                                 " too: give each output its own file");
        seen.push_back({canonical, option});
    }
}

}  // namespace lfrc::realize
