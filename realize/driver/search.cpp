#include "realize/driver/search.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "cas/error.hpp"

namespace lfrc::realize {

namespace {

volatile sig_atomic_t interruptRequested = 0;
void onInterrupt(int) { interruptRequested = 1; }

// SIGINT sets a flag for the lifetime of the guard; the previous handler comes back on every path.
class InterruptGuard {
public:
    InterruptGuard() {
        interruptRequested = 0;
        struct sigaction action {};
        action.sa_handler = onInterrupt;
        sigaction(SIGINT, &action, &previous_);
    }
    ~InterruptGuard() { sigaction(SIGINT, &previous_, nullptr); }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
    bool requested() const { return interruptRequested != 0; }

private:
    struct sigaction previous_ {};
};

class Progress {
public:
    Progress(const SearchOptions& options, long total, const std::string& what)
        : terminal_(options.progress && isatty(STDERR_FILENO)), total_(total), what_(what) {}
    ~Progress() {
        if (shown_) std::fprintf(stderr, "\n");
    }
    void update(long done) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (!terminal_ || elapsed < 1.0) return;
        std::fprintf(stderr, "\rtry-hard: %ld/%ld %s (%.0f s, Ctrl-C keeps the best so far)", done, total_,
                     what_.c_str(), elapsed);
        shown_ = true;
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    bool terminal_;
    long total_;
    std::string what_;
    bool shown_ = false;
};

constexpr long kInternalFailure = -2;  // a worker's score line for a candidate that broke an invariant

// One score in this process or a worker: -1 failed, kInternalFailure with the message.
long scoreCandidate(const reduce::SearchSpace& space, long candidate, std::string& internal) {
    try {
        return reduce::scoreOrFailed(space, candidate);
    } catch (const InternalError& e) {
        internal = e.what();
        return kInternalFailure;
    }
}

void scoreInProcess(const reduce::SearchSpace& space, const InterruptGuard& interrupt, Progress& progress,
                    reduce::Winners& winners, SearchSummary& summary) {
    for (long t = 0; t < space.candidates && !interrupt.requested(); ++t) {
        winners.record(space, t, reduce::scoreOrFailed(space, t));
        progress.update(++summary.evaluated);
    }
}

// Forked workers, each scoring every workers-th candidate and writing "candidate score [message]"
// lines; killed (on an interruption or a throw) and reaped when the pool goes out of scope.
class WorkerPool {
public:
    WorkerPool(const reduce::SearchSpace& space, int workers) {
        std::fflush(nullptr);
        for (int w = 0; w < workers; ++w) {
            int pipefd[2];
            if (pipe(pipefd) != 0) throw NumericalError("try-hard: cannot create a pipe");
            const pid_t pid = fork();
            if (pid < 0) {
                close(pipefd[0]);
                close(pipefd[1]);
                throw NumericalError("try-hard: cannot fork a worker");
            }
            if (pid == 0) {
                close(pipefd[0]);
                runWorker(space, w, workers, pipefd[1]);
            }
            close(pipefd[1]);
            pids_.push_back(pid);
            fds_.push_back(pipefd[0]);
        }
    }
    ~WorkerPool() {
        for (std::size_t w = 0; w < pids_.size(); ++w) {
            if (fds_[w] >= 0) {
                kill(pids_[w], SIGTERM);  // still running: not needed any more
                close(fds_[w]);
            }
            waitpid(pids_[w], nullptr, 0);
        }
    }
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    // Reads what the workers wrote until all are done or an interruption; each line is passed on.
    template <class OnLine>
    void collect(const InterruptGuard& interrupt, OnLine&& onLine) {
        std::vector<std::string> pending(fds_.size());
        std::size_t open = fds_.size();
        while (open > 0 && !interrupt.requested()) {
            std::vector<pollfd> polls;
            for (int fd : fds_) polls.push_back({fd, POLLIN, 0});
            if (poll(polls.data(), polls.size(), 200) < 0) continue;
            for (std::size_t w = 0; w < fds_.size(); ++w) {
                if (fds_[w] < 0 || !(polls[w].revents & (POLLIN | POLLHUP))) continue;
                char buf[4096];
                const ssize_t n = read(fds_[w], buf, sizeof buf);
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
    [[noreturn]] static void runWorker(const reduce::SearchSpace& space, int w, int workers, int fd) {
        // The worker has its own copy of every GiNaC object.
        signal(SIGINT, SIG_DFL);
        FILE* out = fdopen(fd, "w");
        for (long t = w; t < space.candidates; t += workers) {
            std::string internal;
            const long score = scoreCandidate(space, t, internal);
            std::fprintf(out, "%ld %ld %s\n", t, score, internal.c_str());
            std::fflush(out);
            if (score == kInternalFailure) break;
        }
        std::fclose(out);
        _exit(0);
    }

    std::vector<pid_t> pids_;
    std::vector<int> fds_;
};

void scoreInWorkers(const reduce::SearchSpace& space, int workers, const InterruptGuard& interrupt, Progress& progress,
                    reduce::Winners& winners, SearchSummary& summary) {
    std::string internal;
    {
        WorkerPool pool(space, workers);
        pool.collect(interrupt, [&](const std::string& line) {
            long t = 0, score = 0;
            int consumed = 0;
            if (std::sscanf(line.c_str(), "%ld %ld %n", &t, &score, &consumed) < 2) return;
            if (score == kInternalFailure && internal.empty()) internal = line.substr(consumed);
            winners.record(space, t, score);
            progress.update(++summary.evaluated);
        });
    }
    if (!internal.empty()) throw InternalError("in a try-hard worker: " + internal);
}

}  // namespace

SearchOutcome runSearch(const reduce::SearchSpace& space, const SearchOptions& options) {
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int workers =
        static_cast<int>(std::min<long>(options.workers > 0 ? options.workers : cores, space.candidates));
    SearchSummary summary;
    summary.candidates = space.candidates;
    reduce::Winners winners(space.groups);
    {
        InterruptGuard interrupt;
        Progress progress(options, space.candidates, space.what);
        if (workers <= 1) scoreInProcess(space, interrupt, progress, winners, summary);
        else scoreInWorkers(space, workers, interrupt, progress, winners, summary);
        summary.interrupted = interrupt.requested();
    }
    return {space.assemble(winners.best), summary};
}

}  // namespace lfrc::realize
