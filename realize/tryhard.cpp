#include "realize/tryhard.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <thread>

#include "cas/error.hpp"
#include "cas/laurent.hpp"

namespace lfrc {
using namespace GiNaC;

namespace {

volatile sig_atomic_t interruptRequested = 0;
void onInterrupt(int) { interruptRequested = 1; }

struct Entry {
    unsigned row, col;
    reduce::Ordering permuted, fixed;  // permuted: searched; fixed: appended in model order
    long count;                        // permuted.size()!
};

long factorial(std::size_t k) { return k <= 1 ? 1 : static_cast<long>(k) * factorial(k - 1); }

// The rank-th permutation (lexicographic in model order) of the entry's searched parameters.
reduce::Ordering orderingOf(const Entry& e, long rank, const std::vector<symbol>& parameters) {
    std::vector<int> index;
    for (const auto& p : e.permuted)
        index.push_back(static_cast<int>(std::find(parameters.begin(), parameters.end(), p) - parameters.begin()));
    std::sort(index.begin(), index.end());
    // Factorial number system: no need to step through the earlier permutations.
    reduce::Ordering out;
    for (std::size_t k = index.size(); k > 0; --k) {
        const long f = factorial(k - 1);
        const long digit = rank / f;
        rank %= f;
        out.push_back(parameters[index[digit]]);
        index.erase(index.begin() + digit);
    }
    out.insert(out.end(), e.fixed.begin(), e.fixed.end());
    return out;
}

std::vector<Entry> entriesOf(const matrix& m, const std::vector<symbol>& parameters) {
    std::vector<Entry> entries;
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            reduce::Ordering used = reduce::defaultOrdering(m(i, j), parameters);  // highest power first
            Entry e{i, j, {}, {}, 1};
            e.permuted.assign(used.begin(), used.begin() + std::min(used.size(), kMaxPermutedParameters));
            if (used.size() > kMaxPermutedParameters)
                for (const auto& p : parameters)
                    if (std::find(used.begin() + kMaxPermutedParameters, used.end(), p) != used.end()) e.fixed.push_back(p);
            e.count = factorial(e.permuted.size());
            entries.push_back(e);
        }
    return entries;
}

}  // namespace

TryHardResult tryHardScalar(const matrix& m, const reduce::EntryRewrite& rewrite, const std::vector<symbol>& parameters,
                            const TryHardOptions& options) {
    const auto entries = entriesOf(m, parameters);
    std::vector<long> offset{0};
    for (const auto& e : entries) offset.push_back(offset.back() + e.count);
    const long total = offset.back();
    auto candidate = [&](long t) {
        const std::size_t e = std::upper_bound(offset.begin(), offset.end(), t) - offset.begin() - 1;
        return std::pair<std::size_t, long>{e, t - offset[e]};
    };
    auto evaluate = [&](long t) {
        auto [e, rank] = candidate(t);
        const Entry& entry = entries[e];
        return reduce::totalWrittenOrder(rewrite(m(entry.row, entry.col), orderingOf(entry, rank, parameters)), parameters);
    };

    std::vector<std::pair<long, long>> best(entries.size(), {-1, 0});  // (order, rank); -1: none yet
    auto record = [&](long t, long order) {
        auto [e, rank] = candidate(t);
        if (best[e].first < 0 || order < best[e].first || (order == best[e].first && rank < best[e].second))
            best[e] = {order, rank};
    };

    int workers = options.workers > 0 ? options.workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    workers = static_cast<int>(std::min<long>(workers, total));
    TryHardResult result;
    result.candidates = total;
    const auto start = std::chrono::steady_clock::now();
    const bool terminal = options.progress && isatty(STDERR_FILENO);
    bool progressShown = false;
    auto progress = [&](long done) {
        double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!terminal || elapsed < 1.0) return;
        std::fprintf(stderr, "\rtry-hard: %ld/%ld orderings (%.0f s, Ctrl-C keeps the best so far)", done, total, elapsed);
        progressShown = true;
    };

    interruptRequested = 0;
    struct sigaction action {}, previous{};
    action.sa_handler = onInterrupt;
    sigaction(SIGINT, &action, &previous);

    if (workers <= 1) {
        for (long t = 0; t < total && !interruptRequested; ++t) {
            record(t, evaluate(t));
            ++result.evaluated;
            progress(result.evaluated);
        }
    } else {
        std::fflush(nullptr);
        std::vector<pid_t> pids;
        std::vector<int> fds;
        for (int w = 0; w < workers; ++w) {
            int pipefd[2];
            if (pipe(pipefd) != 0) throw Error("try-hard: cannot create a pipe");
            pid_t pid = fork();
            if (pid < 0) throw Error("try-hard: cannot fork a worker");
            if (pid == 0) {
                // Worker: its own copy of every GiNaC object; results back as text lines.
                signal(SIGINT, SIG_DFL);
                close(pipefd[0]);
                FILE* out = fdopen(pipefd[1], "w");
                for (long t = w; t < total; t += workers) {
                    long order;
                    try {
                        order = evaluate(t);
                    } catch (...) {
                        order = -1;  // this ordering failed; others may not
                    }
                    std::fprintf(out, "%ld %ld\n", t, order);
                    std::fflush(out);
                }
                std::fclose(out);
                _exit(0);
            }
            close(pipefd[1]);
            pids.push_back(pid);
            fds.push_back(pipefd[0]);
        }
        std::vector<std::string> pending(workers);
        int open = workers;
        while (open > 0 && !interruptRequested) {
            std::vector<pollfd> polls;
            for (int fd : fds) polls.push_back({fd, POLLIN, 0});
            if (poll(polls.data(), polls.size(), 200) < 0) continue;
            for (int w = 0; w < workers; ++w) {
                if (fds[w] < 0 || !(polls[w].revents & (POLLIN | POLLHUP))) continue;
                char buf[4096];
                ssize_t n = read(fds[w], buf, sizeof buf);
                if (n <= 0) {
                    close(fds[w]);
                    fds[w] = -1;
                    --open;
                    continue;
                }
                pending[w].append(buf, n);
                std::size_t nl;
                while ((nl = pending[w].find('\n')) != std::string::npos) {
                    long t, order;
                    if (std::sscanf(pending[w].c_str(), "%ld %ld", &t, &order) == 2 && order >= 0) record(t, order);
                    ++result.evaluated;
                    pending[w].erase(0, nl + 1);
                }
            }
            progress(result.evaluated);
        }
        for (std::size_t w = 0; w < pids.size(); ++w) {
            if (interruptRequested) kill(pids[w], SIGTERM);
            if (fds[w] >= 0) close(fds[w]);
            waitpid(pids[w], nullptr, 0);
        }
    }
    sigaction(SIGINT, &previous, nullptr);
    if (progressShown) std::fprintf(stderr, "\n");
    result.interrupted = interruptRequested != 0;

    matrix out(m.rows(), m.cols());
    for (std::size_t e = 0; e < entries.size(); ++e) {
        const Entry& entry = entries[e];
        const ex& original = m(entry.row, entry.col);
        if (best[e].first < 0) {  // not reached before the interruption: the entry as it is
            out(entry.row, entry.col) = reduce::smallestForm(original, original, parameters);
            result.orderings.push_back({entry.row, entry.col, {}, reduce::totalWrittenOrder(out(entry.row, entry.col), parameters)});
            continue;
        }
        reduce::Ordering ordering = orderingOf(entry, best[e].second, parameters);
        out(entry.row, entry.col) = reduce::smallestForm(original, rewrite(original, ordering), parameters);
        result.orderings.push_back({entry.row, entry.col, ordering, reduce::totalWrittenOrder(out(entry.row, entry.col), parameters)});
    }
    result.form = reduce::Form::ofEntries(out);
    return result;
}

}  // namespace lfrc
