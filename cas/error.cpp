#include "lfrc/cas/error.hpp"

namespace lfrc {

void assertionFailed(const char* condition, const char* file, int line, const std::string& what) {
    throw InternalError(what + " (" + condition + " failed at " + file + ":" + std::to_string(line) + ")");
}

}  // namespace lfrc
