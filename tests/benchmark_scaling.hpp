// lfrc-bench --scaling (tests/benchmark_scaling.cpp) and --parameters (tests/benchmark_parameters.cpp),
// and what they share: a measurement in a process of its own, the fitted growth exponent.
#pragma once
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace lfrc::bench {
int runScaling();
int runParameters();
int writeParameterModels(const std::string& directory);

// `work` in a forked process of its own, so its peak memory (MB: the process's or its own workers',
// the larger) is its own; its result comes back through a pipe as bytes (a trivially copyable
// type). Nothing when the process fails or runs past `seconds` (0: no limit).
template <class Result>
std::optional<std::pair<Result, double>> inProcessOfItsOwn(const std::function<Result()>& work, unsigned seconds = 0) {
    static_assert(std::is_trivially_copyable_v<Result>);
    struct Sent {
        Result result;
        long workersKilobytes;
    };
    int fd[2];
    if (pipe(fd) != 0) return std::nullopt;
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        if (seconds > 0) alarm(seconds);  // SIGALRM ends the process
        Sent sent{};
        try {
            sent.result = work();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "lfrc-bench: %s\n", e.what());
            _exit(1);
        }
        rusage workers{};
        getrusage(RUSAGE_CHILDREN, &workers);
        sent.workersKilobytes = workers.ru_maxrss;
        _exit(write(fd[1], &sent, sizeof sent) == static_cast<ssize_t>(sizeof sent) ? 0 : 1);
    }
    close(fd[1]);
    Sent sent{};
    const bool got = read(fd[0], &sent, sizeof sent) == static_cast<ssize_t>(sizeof sent);
    close(fd[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    if (!got) return std::nullopt;
    return std::make_pair(sent.result, std::max(usage.ru_maxrss, sent.workersKilobytes) / 1024.0);  // kB on Linux
}

// The least-squares slope of log y against log x over the points with y >= 1 ms.
double growthExponent(const std::vector<double>& x, const std::vector<double>& y);
}  // namespace lfrc::bench
