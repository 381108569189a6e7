// A realization's result as text and back, whole: how a result leaves a worker process (compare's
// rows). Nothing is dropped: the LFRs and their checks, the rewritten form (its expressions as GiNaC
// archives, its constants exactly), the exact LFR and its proof, the substitutions, the notes, the
// pass's choices and the search summary. Numbers are exact (hexadecimal floating point, rationals
// as text), M goes as its bytes (the reader is a fork of the writer: the same layout).
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/driver/pipeline.hpp"

namespace lfrc::realize {

std::string resultText(const RealizeResult& result);
// The result again; its symbols are the model's where a name is one of the model's symbols.
RealizeResult resultOfText(std::string_view text, const cas::Model& model);
// What a worker hands back (a compare row): a result, or why there is none, or both.
std::string outcomeText(const std::string& failure, const std::optional<RealizeResult>& result);
void readOutcome(std::string_view text, const cas::Model& model, std::string& failure,
                 std::optional<RealizeResult>& result);

}  // namespace lfrc::realize
