// The program under mpirun (realize/cli/distributed.cpp): realize's searches shared by the ranks
// give the same bytes as one process. With LFRC_REQUIRE_INTEROP=1 (run.sh test) a missing mpirun or
// a build without MPI fails the test instead of skipping it.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>

#include "tests/support.hpp"

namespace {
using lfrc::test::examplePath;
using lfrc::test::runProgram;

bool required() {
    const char* v = std::getenv("LFRC_REQUIRE_INTEROP");
    return v && std::string(v) == "1";
}

// The command line of `lfrc args` under mpirun with `ranks` processes (root may run it: CI
// containers); mpiOptions go to mpirun.
std::string mpirunCommand(int ranks, const std::string& args, const std::string& mpiOptions = "") {
    return "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np " + std::to_string(ranks) +
           " --oversubscribe " + mpiOptions + " " + LFRC_BINARY + " " + args;
}

lfrc::test::ProgramRun underMpirun(int ranks, const std::string& args) {
    return lfrc::test::runCommand(mpirunCommand(ranks, args));
}

// generic's best --tryhard --beam 5 under mpirun -np 2 (about 25 s: the signal must come before the end,
// and mpirun takes seconds to pass Ctrl-C on), output to `out`, the signal sent to mpirun after 3 s;
// then `after` (shell). The seconds it took.
double signalledSearch(const std::string& signal, const std::string& out, const std::string& mpiOptions,
                       const std::string& after) {
    const std::string command =
        "sh -c '" +
        mpirunCommand(2, "realize " + examplePath("belcastro_generic") + " -m best --tryhard --beam 5", mpiOptions) +
        " > " + out + " 2>&1 & p=$!; sleep 3; kill -" + signal + " $p; wait $p; " + after + "'";
    const auto start = std::chrono::steady_clock::now();
    (void)std::system(command.c_str());  // mpirun's status is 1 after its Ctrl-C, whatever the ranks did
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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

// (Named "mpirun -np 2: ..." as the test above: the sanitizer run leaves both out, since under the
// sanitizers they would check Open MPI's runtime, whose leaks LeakSanitizer reports.)
TEST_CASE("mpirun -np 2: kill -USR1 is Ctrl-C, the ranks stop and rank 0 prints the best so far", "[cli][mpi]") {
    if (!mpiAvailable()) return;
    // mpirun's own Ctrl-C ends the job and its output (exit 1, nothing printed); SIGUSR1 it forwards.
    const std::string out = "/tmp/lfrc-mpi-usr1.txt";
    CHECK(signalledSearch("USR1", out, "", "echo status=$? >> " + out) < 30);
    CHECK_THAT(lfrc::test::readFile(out),
               Catch::Contains("stopped by Ctrl-C") && Catch::Contains("verified") && Catch::Contains("status=0"));
}

TEST_CASE("mpirun -np 2: Ctrl-C of mpirun (its SIGTERM) stops the ranks, rank 0 prints the best so far", "[cli][mpi]") {
    if (!mpiAvailable()) return;
    // mpirun sends SIGTERM a timeout after Ctrl-C and SIGKILL a timeout later: 10 s lets the ranks
    // finish the candidates they are scoring.
    const std::string out = "/tmp/lfrc-mpi-int.txt";
    CHECK(signalledSearch("INT", out, "--mca odls_base_sigkill_timeout 10", "") < 40);
    CHECK_THAT(lfrc::test::readFile(out), Catch::Contains("stopped by Ctrl-C") && Catch::Contains("verified"));
}
