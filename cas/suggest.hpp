// "Did you mean": the known name closest to a mistyped one, for the messages of every layer (model
// keys, names in expressions, the command line's commands and options).
#pragma once
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace lfrc::cas {

// Levenshtein distance: insertions, deletions and substitutions of one character.
std::size_t editDistance(const std::string& a, const std::string& b);

// The known name closest to `unknown`: one it abbreviates first (a prefix), else the fewest edits
// (ties to the earlier); nothing when even that needs more than `maxEdits` edits.
std::optional<std::string> closestName(const std::string& unknown, const std::vector<std::string>& known,
                                       std::size_t maxEdits = std::numeric_limits<std::size_t>::max());

// " (did you mean 'x'?)" when a known name is within two edits (a third of the name's length, at
// least one, fewer than its letters), else "".
std::string didYouMean(const std::string& unknown, const std::vector<std::string>& known);

}  // namespace lfrc::cas
