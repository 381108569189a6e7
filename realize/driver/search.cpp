#include "lfrc/realize/driver/search.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <set>
#include <thread>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/format.hpp"
#include "lfrc/cas/interrupt.hpp"
#include "lfrc/cas/workers.hpp"

namespace lfrc::realize {

using Clock = std::chrono::steady_clock;

ProgressLine::ProgressLine(bool enabled, double delay) : terminal_(enabled && isatty(STDERR_FILENO)), delay_(delay) {}

ProgressLine::~ProgressLine() {
    if (shown_) std::fprintf(stderr, "\n");
}

double ProgressLine::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::show(const std::string& text) {
    if (!terminal_ || elapsed() < delay_) return;
    // Padded, so a shorter line covers a longer one.
    std::fprintf(stderr, "\r%-100s", text.c_str());
    std::fflush(stderr);
    shown_ = true;
}

namespace {

using cas::InterruptGuard;

class Progress {
public:
    Progress(const SearchOptions& options, long total, const std::string& what)
        : line_(options.progress, 1.0), total_(total), what_(what) {}
    double elapsed() const { return line_.elapsed(); }
    void update(long done) {
        const double seconds = elapsed();
        const double left = done > 0 ? seconds * (total_ - done) / done : 0;
        char text[256];
        std::snprintf(text, sizeof text,
                      "try-hard: %ld/%ld %s, %.0f s, about %.0f s left (Ctrl-C keeps the best so far)", done, total_,
                      what_.c_str(), seconds, left);
        line_.show(text);
    }

private:
    ProgressLine line_;
    long total_;
    std::string what_;
};

constexpr long kInternalFailure = -2;  // a worker's score line for a candidate that broke an invariant

// One score in this process or a worker: -1 failed, kInternalFailure with the message.
long scoreCandidate(const reduce::SearchSpace& space, long candidate, std::string& why) {
    try {
        return reduce::scoreOrFailed(space, candidate, &why);
    } catch (const InternalError& e) {
        why = e.what();
        return kInternalFailure;
    }
}

// A search stopped at the floor counts the candidates up to the best as searched, whatever else
// workers scored meanwhile: the figures do not depend on the number of workers.
void noteFloorStop(const reduce::SearchSpace& space, const reduce::Winners& winners, SearchSummary& summary) {
    summary.evaluated = winners.best[0] + 1;
    summary.skipped = space.candidates - summary.evaluated;
}

// Whether the search may stop: one group whose best reached the floor, every candidate before the
// best scored (`scoredPrefix` of them, in index order).
bool floorReached(const reduce::SearchSpace& space, const reduce::Winners& winners, long scoredPrefix) {
    return winners.best[0] >= 0 && space.atFloor(winners.bestScore[0]) && scoredPrefix >= winners.best[0];
}

void scoreInProcess(const reduce::SearchSpace& space, const InterruptGuard& interrupt, Clock::time_point deadline,
                    Progress& progress, reduce::Winners& winners, SearchSummary& summary) {
    for (long t = 0;
         t < space.candidates && !interrupt.requested() && (t < space.mandatory || Clock::now() <= deadline); ++t) {
        std::string why;
        const long score = reduce::scoreOrFailed(space, t, &why);
        winners.record(space, t, score, why);
        progress.update(++summary.evaluated);
        if (floorReached(space, winners, t + 1)) {
            noteFloorStop(space, winners, summary);
            break;
        }
    }
}

// Forked workers, each scoring every workers-th candidate and writing "candidate score [message]"
// lines; killed (on an interruption or a throw) and reaped when the pool goes out of scope.
class WorkerPool {
public:
    WorkerPool(const reduce::SearchSpace& space, int workers) {
        std::fflush(nullptr);
        try {
            for (int w = 0; w < workers; ++w) {
                const cas::Forked child = cas::forkWithPipe("try-hard");
                if (child.pid == 0) runWorker(space, w, workers, child.fd);
                pids_.push_back(child.pid);
                fds_.push_back(child.fd);
            }
        } catch (...) {  // a fork that failed: the workers forked so far are ended (no destructor runs)
            endWorkers();
            throw;
        }
    }
    ~WorkerPool() { endWorkers(); }
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    // Reads what the workers wrote until all are done or an interruption; each line is passed on.
    template <class OnLine, class Stop>
    void collect(const InterruptGuard& interrupt, Stop&& stop, OnLine&& onLine) {
        std::vector<std::string> pending(fds_.size());
        std::size_t open = fds_.size();
        while (open > 0 && !interrupt.requested() && !stop()) {
            std::vector<pollfd> polls;
            for (int fd : fds_) polls.push_back({fd, POLLIN, 0});
            if (poll(polls.data(), polls.size(), 200) < 0) continue;
            for (std::size_t w = 0; w < fds_.size(); ++w) {
                if (fds_[w] < 0 || !(polls[w].revents & (POLLIN | POLLHUP))) continue;
                char buf[4096];
                const ssize_t n = cas::readWorker(fds_[w], buf, sizeof buf);
                if (n <= 0) {
                    close(fds_[w]);
                    fds_[w] = -1;
                    --open;
                    continue;
                }
                pending[w].append(buf, n);
                for (std::size_t nl; (nl = pending[w].find('\n')) != std::string::npos; pending[w].erase(0, nl + 1))
                    onLine(pending[w].substr(0, nl));
            }
        }
    }

private:
    void endWorkers() {
        for (std::size_t w = 0; w < pids_.size(); ++w) {
            if (fds_[w] >= 0) {
                kill(pids_[w], SIGTERM);  // still running: not needed any more
                close(fds_[w]);
            }
            cas::reapWorker(pids_[w]);
        }
    }
    [[noreturn]] static void runWorker(const reduce::SearchSpace& space, int w, int workers, int fd) {
        // The worker has its own copy of every GiNaC object; Ctrl-C is its parent's to handle.
        signal(SIGINT, SIG_DFL);
        FILE* out = fdopen(fd, "w");
        for (long t = w; t < space.candidates; t += workers) {
            std::string why;
            const long score = scoreCandidate(space, t, why);
            for (char& c : why)
                if (c == '\n') c = ' ';
            std::fprintf(out, "%ld %ld %s\n", t, score, why.c_str());
            std::fflush(out);
            if (score == kInternalFailure) break;
        }
        std::fclose(out);
        _exit(0);
    }

    std::vector<pid_t> pids_;
    std::vector<int> fds_;
};

void scoreInWorkers(const reduce::SearchSpace& space, int workers, const InterruptGuard& interrupt,
                    Clock::time_point deadline, Progress& progress, reduce::Winners& winners, SearchSummary& summary) {
    std::string internal;
    std::set<long> ahead;                // scored candidates beyond the prefix (workers score in index order, so few)
    long prefix = 0;                     // candidates 0..prefix-1 are all scored
    reduce::Winners live(space.groups);  // for the floor test as results arrive
    struct Scored {
        long candidate, score;
        std::string why;
    };
    std::vector<Scored> scored;
    {
        WorkerPool pool(space, workers);
        pool.collect(
            interrupt,
            [&] { return (prefix >= space.mandatory && Clock::now() > deadline) || floorReached(space, live, prefix); },
            [&](const std::string& line) {
                long t = 0, score = 0;
                int consumed = 0;
                if (std::sscanf(line.c_str(), "%ld %ld %n", &t, &score, &consumed) < 2) return;
                const std::string why = line.substr(consumed);
                if (score == kInternalFailure && internal.empty()) internal = why;
                live.record(space, t, score, why);
                scored.push_back({t, score, why});
                progress.update(++summary.evaluated);
                ahead.insert(t);  // the prefix: for the floor and the mandatory candidates
                while (!ahead.empty() && *ahead.begin() == prefix) ahead.erase(prefix++);
            });
    }
    // What workers scored beyond the first candidate at the floor is not counted: one process would
    // not have scored it (with a tie-break below the order it could otherwise win).
    long cut = std::numeric_limits<long>::max();
    if (floorReached(space, live, prefix))
        for (const auto& s : scored)
            if (space.atFloor(s.score)) cut = std::min(cut, s.candidate);
    for (const auto& s : scored)
        if (s.candidate <= cut) winners.record(space, s.candidate, s.score, s.why);
    if (floorReached(space, winners, prefix)) noteFloorStop(space, winners, summary);
    if (!internal.empty()) throw InternalError("in a try-hard worker: " + internal);
}

}  // namespace

namespace {
// This process's share of a distributed search, then the winners of all shares: the same winners and
// counts as one process scoring every candidate in index order (stopping at the floor as it would).
void scoreDistributed(const reduce::SearchSpace& space, const Distribution& d, const InterruptGuard& interrupt,
                      Clock::time_point deadline, Progress& progress, reduce::Winners& winners,
                      SearchSummary& summary) {
    using Op = Distribution::Operation;
    constexpr long kNone = std::numeric_limits<long>::max();
    std::vector<std::pair<long, long>> scored;  // (candidate, score) of this share
    std::vector<std::string> why;
    std::string internal;
    bool stopped = false;
    for (long t = d.rank; t < space.candidates; t += d.size) {
        if (interrupt.requested() || (t >= space.mandatory && Clock::now() > deadline)) {
            stopped = true;
            break;
        }
        std::string message;
        const long score = scoreCandidate(space, t, message);
        if (score == kInternalFailure) {
            internal = message;
            break;
        }
        scored.push_back({t, score});
        why.push_back(score < 0 ? message : "");
        progress.update(static_cast<long>(scored.size()));
    }
    std::vector<long> flags{stopped, !internal.empty()};
    d.allReduce(flags, Op::Maximum);
    if (flags[1]) throw InternalError("in a distributed search: " + (internal.empty() ? "another process" : internal));
    // A single-group order search stops at the first candidate that reaches the floor.
    std::vector<long> cut{kNone};
    for (const auto& [t, score] : scored)
        if (space.atFloor(score)) {
            cut[0] = t;
            break;
        }
    d.allReduce(cut, Op::Minimum);
    std::vector<long> bestScore(space.groups, kNone), failed{kNone}, count{0};
    for (const auto& [t, score] : scored) {
        if (t > cut[0]) continue;
        ++count[0];
        if (score < 0) failed[0] = std::min(failed[0], t);
        else bestScore[space.groupOf(t)] = std::min(bestScore[space.groupOf(t)], score);
    }
    d.allReduce(bestScore, Op::Minimum);
    std::vector<long> best(space.groups, kNone);
    for (const auto& [t, score] : scored)
        if (t <= cut[0] && score >= 0 && score == bestScore[space.groupOf(t)])
            best[space.groupOf(t)] = std::min(best[space.groupOf(t)], t);
    d.allReduce(best, Op::Minimum);
    d.allReduce(failed, Op::Minimum);
    d.allReduce(count, Op::Sum);
    for (std::size_t g = 0; g < space.groups; ++g)
        if (best[g] != kNone) winners.record(space, best[g], bestScore[g]);
    if (failed[0] != kNone) {
        std::string message;
        for (std::size_t k = 0; k < scored.size(); ++k)
            if (scored[k].first == failed[0]) message = why[k];
        d.broadcast(message, static_cast<int>(failed[0] % d.size));
        winners.record(space, failed[0], -1, message);
    }
    summary.evaluated = count[0];
    if (cut[0] != kNone) {
        summary.evaluated = cut[0] + 1;
        summary.skipped = space.candidates - summary.evaluated;
    } else if (flags[0]) {
        summary.stopped = "time limit";  // or Ctrl-C somewhere: the best so far
    }
}
}  // namespace

void checkSearchOptions(const SearchOptions& options) {
    const int most = kMaxWorkersPerCore * cas::cores();
    if (options.budget < 0)
        throw OptionError("{budget} must be a number of candidates >= 0 (0: all), not " +
                          std::to_string(options.budget));
    if (options.workers < 0 || options.workers > most)
        throw OptionError("{workers} must be 0 (one per core) to " + std::to_string(most) + " (" +
                          std::to_string(kMaxWorkersPerCore) + " per core), not " + std::to_string(options.workers));
    if (!(options.timeLimit > 0 && options.timeLimit <= 1e7))
        throw OptionError("{time-limit} must be a number of seconds in (0, 1e7], not " +
                          cas::shortest(options.timeLimit));
}

SearchOptions withDeadline(SearchOptions options) {
    if (!options.deadline) options.deadline = deadlineOf(options);
    return options;
}

Clock::time_point deadlineOf(const SearchOptions& options) {
    if (options.deadline) return *options.deadline;
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeLimit));
}

namespace {
std::string stopReason(bool interrupted, bool complete) {
    if (interrupted) return "Ctrl-C";
    return complete ? "" : "time limit";
}
}  // namespace

SearchOutcome runSearch(const reduce::SearchSpace& whole, const SearchOptions& options) {
    checkSearchOptions(options);
    const reduce::SearchSpace space = reduce::budgeted(whole, options.budget);
    const int workers = static_cast<int>(std::min<long>(workerCount(options.workers), space.candidates));
    SearchSummary summary;
    summary.candidates = whole.candidates;
    summary.beyondBudget = whole.candidates - space.candidates;
    summary.what = space.what;
    reduce::Winners winners(space.groups);
    const Clock::time_point deadline = deadlineOf(options);
    {
        InterruptGuard interrupt;
        Progress progress(options, space.candidates, space.what);
        if (options.distribution && options.distribution->size > 1) {
            scoreDistributed(space, *options.distribution, interrupt, deadline, progress, winners, summary);
            if (interrupt.requested()) summary.stopped = "Ctrl-C";
        } else {
            if (workers <= 1) scoreInProcess(space, interrupt, deadline, progress, winners, summary);
            else scoreInWorkers(space, workers, interrupt, deadline, progress, winners, summary);
            summary.stopped =
                stopReason(interrupt.requested(), summary.evaluated + summary.skipped == space.candidates);
        }
        if (summary.skipped > 0) {  // stopped at the floor: no candidate beyond the budget could win either
            summary.skipped += summary.beyondBudget;
            summary.beyondBudget = 0;
        } else if (summary.stopped.empty() && summary.beyondBudget > 0) summary.stopped = "budget";
    }
    return {space.assemble(winners), summary, space.groups == 1 ? winners.bestScore[0] : -1};
}

}  // namespace lfrc::realize
