// Helpers shared by the tests.
#pragma once
#include <ginac/ginac.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <string>
#include <vector>

#include "lfrc/cas/model.hpp"
#include "lfrc/realize/lfr/lfr.hpp"

namespace lfrc::test {

// Three parameters for the thesis examples.
struct Vars {
    GiNaC::symbol d1{"d1"}, d2{"d2"}, d3{"d3"};
    std::vector<GiNaC::symbol> all{d1, d2, d3};
};

// The lfrc program run with `args`: its exit status and what it printed (stdout and stderr).
struct ProgramRun {
    int status;
    std::string output;
};
// A shell command line run with stderr joined to stdout.
inline ProgramRun runCommand(const std::string& commandLine) {
    FILE* pipe = popen((commandLine + " 2>&1").c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}
inline ProgramRun runProgram(const std::string& args) { return runCommand(std::string(LFRC_BINARY) + " " + args); }

// The path of an example model file.
inline std::string examplePath(const std::string& name) { return std::string(LFRC_EXAMPLES) + "/" + name + ".json"; }

// The path of a model kept for the tests (tests/models: regression models that are not examples).
inline std::string testModelPath(const std::string& name) {
    return std::string(LFRC_SOURCE_DIR) + "/tests/models/" + name + ".json";
}

// Writes a file for a test under /tmp (named lfrc-test-FILENAME) and returns its path.
inline std::string writeTestFile(const std::string& fileName, const std::string& text) {
    const std::string path = "/tmp/lfrc-test-" + fileName;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

// The bytes of a file (empty when it cannot be read).
inline std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline cas::Model example(const std::string& name) {
    return cas::readModelFile(std::string(LFRC_EXAMPLES) + "/" + name + ".json");
}

// Block sizes of an LFR in the model's parameter order.
inline std::vector<realize::Index> blockSizes(const cas::Model& m, const realize::Lfr& l) {
    std::vector<realize::Index> out;
    for (std::size_t i = 0; i < m.parameters().size(); ++i) out.push_back(l.parameterSize(static_cast<int>(i)));
    return out;
}

}  // namespace lfrc::test
