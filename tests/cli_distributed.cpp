// The program under mpirun (realize/cli/distributed.cpp): realize's searches shared by the ranks
// give the same bytes as one process. With LFRC_REQUIRE_INTEROP=1 (run.sh test) a missing mpirun or
// a build without MPI fails the test instead of skipping it.
#include <catch2/catch.hpp>
#include <cstdlib>

#include "tests/support.hpp"

namespace {
using lfrc::test::examplePath;
using lfrc::test::runProgram;

bool required() {
    const char* v = std::getenv("LFRC_REQUIRE_INTEROP");
    return v && std::string(v) == "1";
}

// `lfrc args` under mpirun with `ranks` processes (root may run it: CI containers).
lfrc::test::ProgramRun underMpirun(int ranks, const std::string& args) {
    return lfrc::test::runCommand("env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np " +
                                  std::to_string(ranks) + " --oversubscribe " + LFRC_BINARY + " " + args);
}

bool mpiAvailable() {
    const bool built = runProgram("--version").output.find("MPI") != std::string::npos;
    const bool launcher = std::system("command -v mpirun > /dev/null 2>&1") == 0;
    if (built && launcher) return true;
    if (required()) FAIL("LFRC_REQUIRE_INTEROP=1 but " << (built ? "mpirun is missing" : "lfrc was built without MPI"));
    WARN("skipped: " << (built ? "mpirun is missing" : "lfrc was built without MPI"));
    return false;
}
}  // namespace

TEST_CASE("mpirun -np 2: the deep search and the try-hard searches give the bytes of one process", "[cli][mpi]") {
    if (!mpiAvailable()) return;
    // best --tryhard: a one-group search judged after n-D reduction (a29: all 488 starting points;
    // hecker_ex3_4: stopped at the lower bound); horner: a per-entry ordering search.
    for (const std::string& args :
         {"realize " + examplePath("hecker_rcam_a29") + " -m best --tryhard --normalize --minimize nd",
          "realize " + examplePath("hecker_ex3_4") + " -m best --tryhard",
          "realize " + examplePath("hecker_rcam_a29") + " -m horner --tryhard --normalize"}) {
        INFO(args);
        const auto single = runProgram(args + " --json --no-timing");
        REQUIRE(single.status == 0);
        for (int ranks : {2, 3}) {
            const auto shared = underMpirun(ranks, args + " --json --no-timing");
            CHECK(shared.status == 0);
            CHECK(shared.output == single.output);
        }
    }
    // The other commands run on rank 0 alone, and only rank 0 prints: help and errors once.
    CHECK(underMpirun(2, "--version").output == runProgram("--version").output);
    const auto missing = underMpirun(2, "realize /nonexistent.json");
    CHECK(missing.status != 0);
    CHECK(missing.output.find("lfrc: error") == missing.output.rfind("lfrc: error"));
    const auto bound = underMpirun(2, "bound " + examplePath("hecker_ex3_4"));
    CHECK(bound.status == 0);
    CHECK(bound.output == runProgram("bound " + examplePath("hecker_ex3_4")).output);
}
