#include "lfrc/cas/suggest.hpp"

#include <algorithm>
#include <numeric>

namespace lfrc::cas {

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), 0);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::optional<std::string> closestName(const std::string& unknown, const std::vector<std::string>& known,
                                       std::size_t maxEdits) {
    if (known.empty()) return std::nullopt;
    auto distance = [&](const std::string& k) {
        return !unknown.empty() && k.rfind(unknown, 0) == 0 ? 0 : editDistance(unknown, k);
    };
    const auto closest = std::min_element(known.begin(), known.end(),
                                          [&](const auto& a, const auto& b) { return distance(a) < distance(b); });
    if (distance(*closest) > maxEdits) return std::nullopt;
    return *closest;
}

std::string didYouMean(const std::string& unknown, const std::vector<std::string>& known) {
    // Fewer edits than the name has letters: one letter is one edit from any other.
    const std::size_t allowed = std::min({std::size_t{2}, std::max<std::size_t>(1, (unknown.size() + 1) / 3),
                                          unknown.size() - std::min<std::size_t>(unknown.size(), 1)});
    const auto closest = closestName(unknown, known, allowed);
    return closest && *closest != unknown ? " (did you mean '" + *closest + "'?)" : "";
}

}  // namespace lfrc::cas
