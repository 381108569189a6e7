// "Never stuck, never a crash": each hostile case ends quickly with a result or a clear error.
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <signal.h>

#include "lfrc/realize/driver/methods.hpp"
#include "tests/support.hpp"

namespace {
using lfrc::test::runProgram;

std::string writeFile(const std::string& name, const std::string& text) {
    return lfrc::test::writeTestFile("limits-" + name, text);
}

std::string modelWithEntry(const std::string& entry) {
    return "{\"name\": \"t\", \"parameters\": [\"x\"], \"matrix\": [[\"" + entry + "\"]]}";
}

std::string sumOf(int count, std::string* names) {
    std::string sum;
    for (int i = 0; i < count; ++i) {
        *names += (i ? "," : "") + ("p" + std::to_string(i));
        sum += (i ? "+" : "") + ("p" + std::to_string(i));
    }
    return sum;
}

// p0*p1 + p1*p2 + ...: written order 2(count - 1), lower bound count, so no search stops at the bound.
std::string chainOf(int count, std::string* names) {
    std::string sum;
    for (int i = 0; i < count; ++i) {
        *names += (i ? "," : "") + ("p" + std::to_string(i));
        if (i) sum += (i > 1 ? "+" : "") + ("p" + std::to_string(i - 1) + "*p" + std::to_string(i));
    }
    return sum;
}
}  // namespace

TEST_CASE("the reader: no recursion that input drives deep, limits with clear messages", "[cli][limits]") {
    const auto signs = runProgram("realize " + writeFile("signs.json", modelWithEntry(std::string(200000, '-') + "x")));
    CHECK(signs.status == 1);
    CHECK_THAT(signs.output, Catch::Contains("too long (at most 100000)"));
    CHECK(signs.output.size() < 400);  // an excerpt, not the entry
    const auto constant =
        runProgram("realize " + writeFile("constant.json",
                                          "{\"name\": \"t\", \"parameters\": [\"x\"], "
                                          "\"constants\": {\"c\": \"" +
                                              std::string(200000, '+') + "2\"}, \"matrix\": [[\"c*x\"]]}"));
    CHECK(constant.status == 1);
    const auto many = runProgram("realize " + writeFile("many.json", modelWithEntry(std::string(90001, '-') + "x")));
    CHECK(many.status == 0);  // 90,001 signs: read in a loop, -x
    CHECK_THAT(many.output, Catch::Contains("order     1"));
    const auto nested = runProgram(
        "realize " + writeFile("nested.json", modelWithEntry(std::string(5000, '(') + "x" + std::string(5000, ')'))));
    CHECK(nested.status == 1);
    CHECK_THAT(nested.output, Catch::Contains("nested too deeply"));
    CHECK(nested.output.size() < 400);
    std::string zeros = "{\"name\": \"z\", \"parameters\": [\"x\"], \"matrix\": [";
    for (int i = 0; i < 400; ++i) {
        zeros += std::string(i ? "," : "") + "[";
        for (int j = 0; j < 400; ++j) zeros += std::string(j ? "," : "") + "\"0\"";
        zeros += "]";
    }
    const auto big = runProgram("realize " + writeFile("zeros.json", zeros + "]}"));
    CHECK(big.status == 1);
    CHECK_THAT(big.output, Catch::Contains("400 x 400 entries, more than a model may have"));
}

TEST_CASE("messages name the key, the character and the real cause", "[cli][limits]") {
    struct Case {
        std::string label, json, expected;
    };
    for (const Case& c : {Case{"nul", modelWithEntry("x +\\u0000 1"), "NUL byte"},
                          Case{"utf8", modelWithEntry("x + \xce\xb1"), "unexpected '\xce\xb1' (not an ASCII letter"},
                          Case{"name", "{\"name\": 5, \"parameters\": [\"x\"], \"matrix\": [[\"x\"]]}",
                               "'name' must be a string, not 5"},
                          Case{"pname",
                               "{\"name\": \"t\", \"parameters\": [{\"name\": 5, \"min\": 0, \"max\": 1}], "
                               "\"matrix\": [[\"x\"]]}",
                               "parameters[0].name must be a string, not 5"},
                          Case{"huge",
                               "{\"name\": \"t\", \"parameters\": [\"x\"], \"matrix\": [[\"x\"]], "
                               "\"published\": 2.5e5555555555}",
                               "invalid JSON"}}) {
        INFO(c.label);
        const auto r = runProgram("realize " + writeFile(c.label + ".json", c.json));
        CHECK(r.status == 1);
        CHECK_THAT(r.output, Catch::Contains(c.expected));
    }
    const auto directory = runProgram("realize /tmp");
    CHECK(directory.status == 1);
    CHECK_THAT(directory.output, Catch::Contains("is a directory, not a model file"));
    const auto split = runProgram("realize -e d1+d2 -p d1,d2 -m vs_etd --split d1/d1");
    CHECK(split.status == 1);
    CHECK_THAT(split.output, Catch::Contains("'d1' is in two factors"));
}

TEST_CASE("options are validated at the boundary", "[cli][limits]") {
    for (const char* option : {"--workers -5", "--workers 1000", "--svd-tol -1", "--svd-tol nan", "--rank-tol 0",
                               "--time-limit 0", "--max-order 0", "--max-order 99999999999"}) {
        INFO(option);
        const auto r = runProgram(std::string("realize -e x -p x ") + option);
        CHECK(r.status == 1);
        CHECK_THAT(r.output, Catch::Contains(std::string(option).substr(0, std::string(option).find(' '))));
    }
    CHECK(runProgram("realize -e x -p x --seed -1").status == 2);
    CHECK(runProgram("realize -e x -p x --max-order 99999999999999999999").status != 0);
}

TEST_CASE("caps before the work, budgets for searches", "[cli][limits]") {
    const auto expansion = runProgram("realize -e \"(d1+d2+d3+d4)^225\" -p d1,d2,d3,d4");
    CHECK(expansion.status == 1);
    CHECK_THAT(expansion.output, Catch::Contains("more than 1e5 terms"));
    CHECK(runProgram("realize -e \"(d1+d2+d3+d4)^225\" -p d1,d2,d3,d4 -m written --max-order 500").status == 1);
    const auto chain = runProgram("realize -e x^1000 -p x --json --no-timing");
    CHECK(chain.status == 0);
    CHECK_THAT(chain.output, Catch::Contains("\"order\": 1000") && Catch::Contains("\"verified\": true"));
    const auto wide = runProgram("realize -e \"x^2 + x\" -p x:-1e200:1e200 --normalize --minimize nd");
    CHECK(wide.status == 3);  // refused with the reason, at once

    // Reciprocals that do not occur are not searched, and beyond 8 parameters the splits are not
    // enumerated (2^31 for these 32) but the guided split and its moves of one and two variables are
    // scored: 1 + 32 + 32 * 31 / 2 candidates.
    std::string names32, names40, names64;
    const std::string sum32 = chainOf(32, &names32), sum40 = sumOf(40, &names40), sum64 = sumOf(64, &names64);
    const auto splits =
        runProgram("realize -e " + sum32 + " -p " + names32 + " -m vs_etd --tryhard --time-limit 1 --json --no-timing");
    CHECK(splits.status == 0);
    CHECK_THAT(splits.output, Catch::Contains("\"candidates\": 529"));
    // 64 parameters: searched too (no longer refused), at the lower bound 64 at once.
    const auto many = runProgram("realize -e " + sum64 + " -p " + names64 + " -m vs_etd --tryhard");
    CHECK(many.status == 0);
    CHECK_THAT(many.output, Catch::Contains("order     64"));
    const auto withReciprocals = runProgram("realize -e \"" + sum32 + " + 1/p0\" -p p0:1:2" + names32.substr(2) +
                                            " -m vs_etd --tryhard --time-limit 1 --json --no-timing");
    CHECK_THAT(withReciprocals.output, Catch::Contains("\"candidates\": 562"));  // 33 variables
    const auto plain = runProgram("realize -e " + sum40 + " -p " + names40 + " -m vs_etd --time-limit 1");
    CHECK(plain.status == 0);
    CHECK_THAT(plain.output, Catch::Contains("guided by which parameters meet in a term, of 2^39 splits, stopped at "
                                             "the lower bound 40"));
    // 8! orderings; an entry the search did not reach keeps the pass's own ordering, so the cut
    // search costs what plain horner does (52 s on 12 such factors, 1 s on these 8).
    std::string names8, product8;
    for (int i = 0; i < 8; ++i) {
        names8 += (i ? "," : "") + ("p" + std::to_string(i));
        product8 += (i ? "*" : "") + ("(p" + std::to_string(i) + " + 1)");
    }
    const auto orderings = runProgram("realize -e \"" + product8 + " + p0^2\" -p " + names8 +
                                      " -m horner --tryhard --time-limit 1 --json --no-timing");
    CHECK(orderings.status == 0);
    CHECK_THAT(orderings.output, Catch::Contains("\"candidates\": 40320") && Catch::Contains("\"time limit\""));
}

namespace {
long orderIn(const std::string& output) {
    const auto at = output.find("\"order\": ");
    return at == std::string::npos ? -1 : std::stol(output.substr(at + 9));
}
}  // namespace

TEST_CASE("a search cut by its budget is no worse than no search, and every error has its reason",
          "[cli][limits][budget]") {
    const std::string generic = lfrc::test::examplePath("belcastro_generic");
    for (const std::string method : {"horner", "best", "vs_etd", "lht", "nasa"}) {
        INFO(method);
        const auto own = runProgram("realize " + generic + " -m " + method + " --json --no-timing");
        const auto cut =
            runProgram("realize " + generic + " -m " + method + " --tryhard --time-limit 0.001 --json --no-timing");
        REQUIRE(own.status == 0);
        CHECK(cut.status == 0);  // was exit 1 with an empty reason: nothing scored before the deadline
        CHECK(orderIn(cut.output) > 0);
        CHECK(orderIn(cut.output) <= orderIn(own.output));  // horner was 721 at 0.3 s against 446
    }
    // One budget for the command: the pieces of a substituted model share it (it was one per piece).
    const auto start = std::chrono::steady_clock::now();
    const auto aoa = runProgram("realize " + lfrc::test::examplePath("marcos_aoa") +
                                " -m lht --tryhard --time-limit 2 --json --no-timing");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(aoa.status == 0);
    CHECK_THAT(aoa.output, Catch::Contains("\"interrupted\": \"time limit\""));
    CHECK(seconds < 30);  // 2 s of search and the realization; without a shared budget 15 s at 5 s, 223 s at none
    // best's deep search there stops at the floor of the matrix it sees (the model's bound does not
    // count the substituted parameters): its third start reaches it.
    const auto best = runProgram("realize " + lfrc::test::examplePath("marcos_aoa") +
                                 " -m best --tryhard --time-limit 2 --json --no-timing");
    CHECK_THAT(best.output, Catch::Contains("\"stopped_by\": \"lower bound\"") && Catch::Contains("\"evaluated\": 3,"));
}

TEST_CASE("Ctrl-C in compare keeps the rows done", "[cli][limits]") {
    const std::string out = "/tmp/lfrc-limits-interrupt.txt";
    // A chain of 24 parameters: its try-hard searches (2^23 splits) outlast the 2 s before Ctrl-C.
    std::string names, sum = chainOf(24, &names), parameters;
    for (std::size_t k = 0, start = 0; k <= names.size(); ++k)
        if (k == names.size() || names[k] == ',') {
            parameters += (parameters.empty() ? "\"" : ", \"") + names.substr(start, k - start) + "\"";
            start = k + 1;
        }
    const std::string model = lfrc::test::writeTestFile(
        "limits-interrupt.json", "{\"parameters\": [" + parameters + "], \"matrix\": [[\"" + sum + "\"]]}");
    // Forked rows, and rows in the process (--workers 1: a method's own search stops at Ctrl-C as at its
    // time limit; it ran on for minutes).
    for (const std::string workers : {"", " --workers 1"}) {
        INFO("compare" << workers);
        const std::string command = "sh -c '" + std::string(LFRC_BINARY) + " compare --no-timing" + workers + " " +
                                    model + " > " + out +
                                    " 2>&1 & p=$!; sleep 2; kill -INT $p; wait $p; echo status=$? >> " + out + "'";
        const auto started = std::chrono::steady_clock::now();
        REQUIRE(std::system(command.c_str()) == 0);
        CHECK(std::chrono::steady_clock::now() - started < std::chrono::seconds(30));
        std::ifstream in(out);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        // The rows done are kept, one is starred, the others not run.
        CHECK_THAT(text, Catch::Contains("interrupted") && Catch::Contains("\n* ") && Catch::Contains("not run") &&
                             Catch::Contains("status=0"));
    }
}

TEST_CASE("Ctrl-C in compare is prompt when a row has no search to stop", "[cli][limits]") {
    // The rows of none and written on x^1000 + x y^500 + 1 spend 10 s in the n-D reduction of their
    // order 1501 outside any search: their workers are ended kInterruptGrace (2 s) after Ctrl-C (such
    // rows were waited for, over 200 s). The rows run in reverse list order, none and written last:
    // Ctrl-C goes when the worker of the next to last row has been forked (the program's children are
    // watched in /proc), so one of those two is running whatever the machine's speed.
    const std::string out = "/tmp/lfrc-limits-interrupt-rows.txt", pidFile = "/tmp/lfrc-limits-interrupt-rows.pid";
    std::filesystem::remove(out);
    std::filesystem::remove(pidFile);
    const std::string model =
        writeFile("x1000y500.json", "{\"parameters\": [\"x\", \"y\"], \"matrix\": [[\"x^1000 + y^500*x + 1\"]]}");
    const std::string command = "sh -c '" + std::string(LFRC_BINARY) + " compare --workers 2 " + model + " > " + out +
                                " 2>&1 & p=$!; echo $p > " + pidFile + "; wait $p; echo status=$? >> " + out + "' &";
    REQUIRE(std::system(command.c_str()) == 0);
    auto finished = [&] { return lfrc::test::readFile(out).find("status=") != std::string::npos; };
    pid_t program = 0;
    for (int k = 0; k < 500 && program == 0; ++k) {
        std::ifstream(pidFile) >> program;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    REQUIRE(program > 0);
    // A row takes 0.3 s at least here (its checks at order 1500): polled every 10 ms, no worker is missed.
    const std::string children = "/proc/" + std::to_string(program) + "/task/" + std::to_string(program) + "/children";
    const std::size_t rows = lfrc::realize::methods().size();
    std::set<long> forked;
    for (auto start = std::chrono::steady_clock::now();
         forked.size() + 1 < rows && !finished() &&
         std::chrono::steady_clock::now() - start < std::chrono::minutes(5);) {
        std::ifstream in(children);
        for (long pid; in >> pid;) forked.insert(pid);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    REQUIRE(forked.size() + 1 >= rows);
    REQUIRE(!finished());
    const auto signalled = std::chrono::steady_clock::now();
    kill(program, SIGINT);
    while (!finished() && std::chrono::steady_clock::now() - signalled < std::chrono::minutes(1))
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    CHECK(std::chrono::steady_clock::now() - signalled < std::chrono::seconds(6));  // the grace, then the table
    // Exit 0 with the rows done, the running no-search row ended.
    CHECK_THAT(lfrc::test::readFile(out),
               Catch::Contains("its worker did not stop within 2 s") && Catch::Contains("status=0"));
}

namespace {
// The processes whose command line holds `marker` (the program and the workers it forked).
int processesWith(const std::string& marker) {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
        const std::string name = entry.path().filename();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::ifstream in(entry.path() / "cmdline", std::ios::binary);
        const std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        count += cmdline.find(marker) != std::string::npos && cmdline.find(std::string(LFRC_BINARY)) == 0;
    }
    return count;
}
}  // namespace

TEST_CASE("a worker never outlives its parent: compare killed by SIGTERM or SIGKILL leaves no process",
          "[cli][limits][signals]") {
    std::string names, parameters;
    const std::string sum = chainOf(24, &names);
    for (std::size_t k = 0, start = 0; k <= names.size(); ++k)
        if (k == names.size() || names[k] == ',') {
            parameters += (parameters.empty() ? "\"" : ", \"") + names.substr(start, k - start) + "\"";
            start = k + 1;
        }
    for (const char* signal : {"TERM", "KILL"}) {
        // A file of its own per signal: its path tells this run's processes from any other.
        const std::string model =
            lfrc::test::writeTestFile("limits-orphans-" + std::string(signal) + ".json",
                                      "{\"parameters\": [" + parameters + "], \"matrix\": [[\"" + sum + "\"]]}");
        // compare's rows run in workers, whose try-hard searches fork workers of their own.
        const std::string command = "sh -c '" + std::string(LFRC_BINARY) + " compare --workers 2 " + model +
                                    " > /dev/null 2>&1 & p=$!; sleep 2; kill -" + signal + " $p; wait $p'";
        INFO("SIGTERM or SIGKILL: " << signal);
        CHECK(processesWith(model) == 0);
        std::system(command.c_str());
        int left = processesWith(model);
        for (int wait = 0; wait < 50 && left > 0; ++wait) {  // the kernel's kill of the workers is asynchronous
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            left = processesWith(model);
        }
        CHECK(left == 0);
    }
}

TEST_CASE("sparse high powers cost what their terms do, and the lft route is refused before its work",
          "[cli][limits]") {
    // x^60 + y^60: horner and lht took 75 s in GiNaC's factor(), best over 60 s; an entry written at
    // its floor is not rewritten.
    for (const char* method : {"horner", "lht", "best", "confrac"}) {
        INFO(method);
        const auto r = runProgram(std::string("realize -e \"x^60 + y^60\" -p x,y --json --no-timing -m ") + method);
        CHECK(r.status == 0);
        CHECK(orderIn(r.output) == 120);
    }
    // y^60 + 1e-300 x^15 on a box far from the origin: over 20 s (best), now at its floor as written.
    const auto tiny = runProgram("realize -e \"y^60 + 1e-300*x^15\" -p x:0.5:20,y:-1:0 -m best --json --no-timing");
    CHECK(tiny.status == 0);
    CHECK(orderIn(tiny.output) == 75);
    // best's starts: the first written at the floor wins without an n-D reduction of order 1500 (77 s).
    const auto high = runProgram("realize -e \"x^1000 + y^500*x + 1\" -p x,y -m best");
    CHECK(high.status == 0);
    CHECK_THAT(high.output, Catch::Contains("order     1500") && Catch::Contains("start     horner (") &&
                                Catch::Contains("of 3 starting points"));
    // The lower bound of one entry, or a row, is its degree: no Hankel ranks (14 s for this one).
    const std::string x1000 = writeFile("x1000y500-bound.json",
                                        "{\"parameters\": [\"x\", \"y\"], \"matrix\": "
                                        "[[\"x^1000 + y^500*x + 1\"]]}");
    CHECK_THAT(runProgram("bound " + x1000).output, Catch::Contains("lower bound  1500"));
    // The lft route of a CSTR with (cA + cB + q)^30: 61 s and 4.3 GB, then refused; x^1000 + u: 300 s.
    const std::string cstr = writeFile(
        "cstr30.json",
        "{\"states\": [{\"name\": \"cA\", \"min\": 0, \"max\": 10, \"nominal\": 4}, {\"name\": \"cB\", \"min\": 0, "
        "\"max\": 5, \"nominal\": 1}], \"inputs\": [{\"name\": \"q\", \"min\": \"0.1\", \"max\": 2, \"nominal\": 1}], "
        "\"dynamics\": {\"cA\": \"10*q - cA*q - cA - (cA + cB + q)^30/10^33\", \"cB\": \"-cB*q + cA - 2*cB\"}}");
    const std::string power = writeFile(
        "x1000u.json",
        "{\"states\": [{\"name\": \"x\", \"min\": 0, \"max\": 1, \"nominal\": \"1/2\"}], \"inputs\": "
        "[{\"name\": \"u\", \"min\": -1, \"max\": 1, \"nominal\": 0}], \"dynamics\": {\"x\": \"x^1000 + u\"}}");
    for (const std::string& model : {cstr, power}) {
        INFO(model);
        const auto lft = runProgram("linearize " + model + " --route lft");
        CHECK(lft.status == 1);
        CHECK_THAT(lft.output, Catch::Contains("above the route's limit") && Catch::Contains("--route symbolic"));
        CHECK(runProgram("linearize " + model).status == 0);
    }
}

TEST_CASE("the validation gaps: each input named, one exit status per kind", "[cli][limits]") {
    const std::string missile = lfrc::test::examplePath("short_period_missile");
    struct Refused {
        std::string args, says;
    };
    for (const auto& [args, says] : std::vector<Refused>{
             {"linearize " + missile + " --at alpha=5,alpha=6", "'alpha' is given more than once"},
             {"realize -e \"x*y + x^2\" -p x,y -m vs_etd --split x//y", "factor 2 is empty"},
             {"realize -e \"x*y + x^2\" -p x,y -m vs_etd --split x,,/y", "an empty name in factor 1"},
             {"realize -e \"x*y + x^2\" -p x,y -m horner --order x,x", "'x' is given more than once"},
             {"realize -e x -p x --tryhard --time-limit 1e300", "not 1e+300"},
             {"realize -e \"1e300*x^3\" -p x:1e100:1e101", "beyond the range of a double"},
             {"realize -e \"1e300*x^3\" -p x:1e100:1e101 --normalize", "beyond the range of a double"},
         }) {
        INFO(args);
        const auto r = runProgram(args);
        CHECK(r.status == 1);
        CHECK_THAT(r.output, Catch::Contains(says));
        CHECK(r.output.size() < 400);  // no 300-digit numbers
    }
    const auto nullNumber = runProgram("realize " + writeFile("null.json",
                                                              "{\"parameters\": [{\"name\": \"x\", "
                                                              "\"min\": null, \"max\": 1}], "
                                                              "\"matrix\": [[\"x\"]]}"));
    CHECK(nullNumber.status == 1);
    CHECK_THAT(nullNumber.output, Catch::Contains("not null") && !Catch::Contains("null null"));
    // An --lfr file's sizes are whole numbers (2.5 was read as 2).
    const std::string model = writeFile("lfr-model.json", modelWithEntry("x^2"));
    const auto saved = runProgram("realize " + model + " --json --no-timing");
    REQUIRE(saved.status == 0);
    std::string text = saved.output;
    const auto size = text.find("\"size\": 2");
    REQUIRE(size != std::string::npos);
    text.replace(size, 9, "\"size\": 2.5");
    const auto halves = runProgram("eval " + model + " --lfr " + writeFile("half.json", text) + " --at x=0.5");
    CHECK(halves.status == 1);
    CHECK_THAT(halves.output, Catch::Contains("must be a whole number >= 0, not 2.5"));
    // A trim family that leaves its variable's range is said (the missile's elevator reaches -37.8
    // degrees at Mach 2, alpha 20, beyond +-25); a constant trim outside it is refused.
    const auto family = runProgram("linearize " + missile);
    CHECK(family.status == 0);
    CHECK_THAT(family.output, Catch::Contains("warning   trim delta = -(3890/103) at Mach = 2, alpha_eq = 20 lies "
                                              "outside its range [-25, 25]"));
    const auto constant =
        runProgram("linearize " + writeFile("trim.json",
                                            "{\"states\": [{\"name\": \"x\", \"min\": 0, \"max\": 1, \"nominal\": 0}], "
                                            "\"inputs\": [{\"name\": \"u\", \"min\": -1, \"max\": 1, \"nominal\": 0}], "
                                            "\"dynamics\": {\"x\": \"-x + u\"}, \"trim\": {\"u\": \"3\"}}"));
    CHECK(constant.status == 1);
    CHECK_THAT(constant.output, Catch::Contains("trim: u = 3 lies outside its range [-1, 1]"));
}
