#include "lfrc/cas/workers.hpp"

#include <dlfcn.h>
#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interrupt.hpp"

namespace lfrc::cas {

Forked forkWithPipe(const std::string& what) {
    int pipefd[2];
    if (pipe(pipefd) != 0) throw NumericalError(what + ": cannot create a pipe");
    const pid_t parent = getpid();
    // Signals wait until the child has its own handling: a handler inherited from the parent (a test
    // framework's, say) running inside fork's return in the child can deadlock on malloc's lock.
    sigset_t all, previous;
    sigfillset(&all);
    sigprocmask(SIG_BLOCK, &all, &previous);
    const pid_t pid = fork();
    if (pid == 0) {
        // SIGTERM (a worker no longer needed) ends it, whatever handler the program installed. A
        // worker never outlives its parent: the kernel kills it when the parent dies, by any signal
        // or exit; the parent may have died before the request was made.
        signal(SIGTERM, SIG_DFL);
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(1);
    }
    sigprocmask(SIG_SETMASK, &previous, nullptr);
    if (pid < 0) {
        close(pipefd[0]);
        close(pipefd[1]);
        throw NumericalError(what + ": cannot fork a worker");
    }
    close(pipefd[pid == 0 ? 0 : 1]);
    return {pid, pipefd[pid == 0 ? 1 : 0]};
}

void reapWorker(pid_t pid) {
    while (waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
}

ssize_t readWorker(int fd, char* buffer, std::size_t size) {
    ssize_t n;
    do n = read(fd, buffer, size);
    while (n < 0 && errno == EINTR);
    return n;
}

void tuneProgramForWorkers() {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    // What OPENBLAS_NUM_THREADS=1 gives at load: the pool shut down and sized one. Looked up by name,
    // so that another BLAS links as well.
    if (std::getenv("OPENBLAS_NUM_THREADS")) return;
    auto* poolSize = static_cast<int*>(dlsym(RTLD_DEFAULT, "blas_num_threads"));
    auto* setThreads = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    auto* shutdown = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "blas_thread_shutdown_"));
    if (!poolSize || !setThreads || !shutdown) return;
    setThreads(1);
    shutdown();
    *poolSize = 1;
}

int cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

int workerCount(int workers) { return workers > 0 ? workers : cores(); }

std::vector<bool> runForked(long count, int workers, const std::function<std::string(long)>& task,
                            const std::function<void(long, std::optional<std::string>)>& onDone,
                            const std::function<void(long)>& onStart) {
    struct Running {
        long task;
        pid_t pid;
        int fd;
        std::string text;
    };
    std::vector<bool> started(count, false);
    std::vector<Running> running;
    // A throw (a callback's, a failed fork) leaves no worker behind, not even a zombie: each is
    // ended and reaped on the way out.
    struct ReapOnExit {
        std::vector<Running>& running;
        ~ReapOnExit() {
            for (const auto& r : running) {
                kill(r.pid, SIGKILL);
                close(r.fd);
                reapWorker(r.pid);
            }
        }
    } reap{running};
    bool forwarded = false, killed = false;
    std::chrono::steady_clock::time_point forwardedAt;
    long next = 0;
    const int most = workerCount(workers);
    std::fflush(nullptr);
    // The heap's free memory given back first: a worker that allocated in it would copy each page it
    // touches (copy-on-write), where fresh pages are only zeroed (a long-lived parent such as
    // lfrc-bench holds hundreds of MB free after its large models; tuneProgramForWorkers keeps it).
    malloc_trim(0);
    while (next < count || !running.empty()) {
        while (next < count && static_cast<int>(running.size()) < most && !InterruptGuard::requested()) {
            const Forked child = forkWithPipe("a worker");
            if (child.pid == 0) {  // the worker has its own copy of every GiNaC object
                std::string text;
                try {
                    text = task(next);
                } catch (...) {  // a task reports its own failures; anything else is a dead worker
                    _exit(1);
                }
                // The length first: a result cut short (a crash) is told from a complete one.
                const std::string length = std::to_string(text.size()) + "\n";
                for (const std::string* part : {&length, static_cast<const std::string*>(&text)})
                    for (std::size_t at = 0; at < part->size();) {
                        const ssize_t n = write(child.fd, part->data() + at, part->size() - at);
                        if (n <= 0) _exit(1);
                        at += static_cast<std::size_t>(n);
                    }
                _exit(0);
            }
            running.push_back({next, child.pid, child.fd, {}});  // first: reaped even if onStart throws
            started[next] = true;
            if (onStart) onStart(next);
            ++next;
        }
        if (next < count && InterruptGuard::requested()) next = count;  // no more tasks after Ctrl-C
        if (InterruptGuard::requested() && !forwarded) {
            for (const auto& r : running) kill(r.pid, SIGINT);  // they stop with what they have
            forwarded = true;
            forwardedAt = std::chrono::steady_clock::now();
        }
        // A task with no search to stop (a long realization) does not hear the request: after the
        // grace it is ended, so that Ctrl-C is prompt (its result is lost, onDone(task, nullopt)).
        if (forwarded && !killed && std::chrono::steady_clock::now() - forwardedAt > kInterruptGrace) {
            for (const auto& r : running) kill(r.pid, SIGKILL);
            killed = true;
        }
        if (running.empty()) break;
        std::vector<pollfd> polls;
        for (const auto& r : running) polls.push_back({r.fd, POLLIN, 0});
        if (poll(polls.data(), polls.size(), 200) < 0) continue;
        for (std::size_t k = running.size(); k-- > 0;) {
            if (!(polls[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            char buf[65536];
            const ssize_t n = readWorker(running[k].fd, buf, sizeof buf);
            if (n > 0) {
                std::string& text = running[k].text;
                const bool first = text.empty();
                text.append(buf, static_cast<std::size_t>(n));
                // The length comes first (in the first read, a pipe's 4 KB at least): room for all of it.
                if (const std::size_t newline = text.find('\n'); first && newline != std::string::npos)
                    text.reserve(newline + 1 + std::stoul(text.substr(0, newline)));
                continue;
            }
            close(running[k].fd);
            reapWorker(running[k].pid);
            std::optional<std::string> result;
            std::string& text = running[k].text;
            const std::size_t newline = text.find('\n');
            if (newline != std::string::npos && text.size() - newline - 1 == std::stoul(text.substr(0, newline)))
                result = std::move(text.erase(0, newline + 1));
            const long done = running[k].task;
            running.erase(running.begin() + static_cast<long>(k));
            onDone(done, std::move(result));  // may throw: the others are reaped by `reap`
        }
    }
    return started;
}

}  // namespace lfrc::cas
