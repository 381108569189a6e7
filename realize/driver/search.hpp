// The driver of every try-hard search (reduce::SearchSpace): candidates scored in forked worker
// processes (GiNaC objects must never be touched by two threads), results back through pipes as
// numbers; per group the lowest score wins, ties to the lower index, so the result does not depend
// on the number of workers. Ctrl-C stops the search with the best found so far.
#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lfrc/cas/workers.hpp"
#include "lfrc/reduce/pass.hpp"

namespace lfrc::realize {

// Cooperating processes that share a search (the ranks of an MPI run; the program provides them,
// realize/cli/distributed.cpp): process `rank` of `size` scores the candidates t with
// t % size == rank in itself, then all combine what they found, so each has the winners of one
// process searching alone, bit for bit (the same candidate wins, the same counts are reported).
struct Distribution {
    int rank = 0, size = 1;
    enum class Operation { Minimum, Maximum, Sum };
    // Element-wise over all processes, in place; every process calls it with a vector of the same length.
    std::function<void(std::vector<long>&, Operation)> allReduce;
    std::function<void(std::string&, int root)> broadcast;  // root's text to every process
};

struct SearchOptions {
    int workers = 0;         // 0: one per core; at most kMaxWorkersPerCore per core
    bool progress = true;    // a progress line (with an estimate of the time left) on a terminal after a second
    double timeLimit = 300;  // seconds; then the search stops with the best found so far
    // The command's budget: timeLimit from its start, set once (withDeadline) and shared by every
    // search under it (the pieces of a substituted model, the rows of compare, best's starts).
    std::optional<std::chrono::steady_clock::time_point> deadline;
    // --budget: the candidates each search scores per group, its most promising first (0: all). Unlike
    // the time limit it gives the same result every run; compare's default keeps its table quick.
    long budget = 0;
    // Shared with other processes (no forked workers then); nullptr: this process alone.
    std::shared_ptr<const Distribution> distribution;
};
constexpr int kMaxWorkersPerCore = 4;
// InputError naming the option when --workers or --time-limit is out of range.
void checkSearchOptions(const SearchOptions& options);
// The options with the deadline set, timeLimit from now, unless a caller set it already.
SearchOptions withDeadline(SearchOptions options);
// The deadline of the options (timeLimit from now when none was set).
std::chrono::steady_clock::time_point deadlineOf(const SearchOptions& options);

struct SearchSummary {
    long candidates = 0;
    long evaluated = 0;
    std::string stopped;    // a search that stopped early, with the best so far: "Ctrl-C", "time limit" or "budget"
    long beyondBudget = 0;  // candidates not scored because of the budget (--budget; compare without --deep)
    bool ownResultKept = false;  // stopped by the time limit above the method's own result, which is kept
    long skipped = 0;            // candidates left out because the best reached the lower bound (SearchSpace::floor)
    std::string what;            // what a candidate is: "orderings", "splits", "starting points", ...
    // Cut short by the time limit or the budget (not Ctrl-C): the caller keeps the method's own
    // result where it is better.
    bool cutShort() const { return stopped == "time limit" || stopped == "budget"; }
};

struct SearchOutcome {
    reduce::Rewritten rewritten;
    SearchSummary summary;
    long bestScore = -1;  // a one-group search: its winner's score (-1: none, or several groups)
};

// One line of progress on standard error, rewritten in place, when it is a terminal (and `enabled`)
// and `delay` seconds have passed; a newline when it is gone.
class ProgressLine {
public:
    ProgressLine(bool enabled, double delay);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;
    double elapsed() const;
    void show(const std::string& text);

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    bool terminal_;
    double delay_;
    bool shown_ = false;
};

SearchOutcome runSearch(const reduce::SearchSpace& space, const SearchOptions& options);

// Worker processes (cas/workers.hpp), named here as the driver always has.
using cas::runForked;
using cas::workerCount;

}  // namespace lfrc::realize
