// Helpers shared by the tests.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "cas/model.hpp"
#include "realize/lfr/lfr.hpp"

namespace lfrc::test {

// Three parameters for the thesis examples.
struct Vars {
    GiNaC::symbol d1{"d1"}, d2{"d2"}, d3{"d3"};
    std::vector<GiNaC::symbol> all{d1, d2, d3};
};

inline cas::Model example(const std::string& name) {
    return cas::readModelFile(std::string(LFRC_EXAMPLES) + "/" + name + ".json");
}

// Block sizes of an LFR in the model's parameter order.
inline std::vector<realize::Index> blockSizes(const cas::Model& m, const realize::Lfr& l) {
    std::vector<realize::Index> out;
    for (std::size_t i = 0; i < m.parameters().size(); ++i) out.push_back(l.blockSize(static_cast<int>(i)));
    return out;
}

}  // namespace lfrc::test
