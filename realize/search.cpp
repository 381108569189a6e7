#include "realize/search.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "cas/error.hpp"

namespace lfrc {

namespace {
volatile sig_atomic_t interruptRequested = 0;
void onInterrupt(int) { interruptRequested = 1; }
}  // namespace

SearchResult parallelMinimum(long total, std::size_t groups, const std::function<std::size_t(long)>& groupOf,
                             const std::function<long(long)>& evaluate, const SearchOptions& options,
                             const std::string& what) {
    SearchResult result;
    result.best.assign(groups, -1);
    result.bestOrder.assign(groups, -1);
    auto record = [&](long t, long order) {
        if (order < 0) return;
        const std::size_t g = groupOf(t);
        if (result.best[g] < 0 || order < result.bestOrder[g] || (order == result.bestOrder[g] && t < result.best[g])) {
            result.best[g] = t;
            result.bestOrder[g] = order;
        }
    };
    int workers = options.workers > 0 ? options.workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    workers = static_cast<int>(std::min<long>(workers, total));
    const auto start = std::chrono::steady_clock::now();
    const bool terminal = options.progress && isatty(STDERR_FILENO);
    bool progressShown = false;
    auto progress = [&](long done) {
        double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!terminal || elapsed < 1.0) return;
        std::fprintf(stderr, "\rtry-hard: %ld/%ld %s (%.0f s, Ctrl-C keeps the best so far)", done, total, what.c_str(), elapsed);
        progressShown = true;
    };

    interruptRequested = 0;
    struct sigaction action {}, previous{};
    action.sa_handler = onInterrupt;
    sigaction(SIGINT, &action, &previous);

    if (workers <= 1) {
        for (long t = 0; t < total && !interruptRequested; ++t) {
            long order;
            try {
                order = evaluate(t);
            } catch (const Error&) {
                order = -1;
            }
            record(t, order);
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
                        order = -1;  // this candidate failed; others may not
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
                    if (std::sscanf(pending[w].c_str(), "%ld %ld", &t, &order) == 2) record(t, order);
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

    return result;
}

}  // namespace lfrc
