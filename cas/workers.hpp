// Worker processes: forked children that report through a pipe and never outlive their parent
// (searches, compare's rows, the MAT-file v7.3 writer). Ctrl-C is an InterruptGuard's request.
#pragma once
#include <sys/types.h>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lfrc::cas {

// A pipe and a forked process that writes into it: in the child pid is 0 and fd the write end,
// in this process fd is the read end. The child ends on SIGTERM whatever handler the program
// installed, and is killed by the kernel when its parent dies. NumericalError when it cannot fork.
struct Forked {
    pid_t pid;
    int fd;
};
Forked forkWithPipe(const std::string& what);
// Waits for a worker's end, through the signals that interrupt the wait (Ctrl-C's handler has no
// SA_RESTART): a worker not waited for stays a zombie child of its parent.
void reapWorker(pid_t pid);
// read() of a worker's pipe, again where a signal interrupted it: > 0 bytes, 0 at its end, < 0 an error.
ssize_t readWorker(int fd, char* buffer, std::size_t size);

// For a program (lfrc, lfrc-bench), not a host of the library such as Python, whose allocator and BLAS
// are its own: glibc keeps large blocks in the heap (an order-1091 M is 10 MB, allocated again and
// again; mapped anew, its pages faulted in every worker: a sixth of compare's CPU time), and OpenBLAS
// runs one thread (unless OPENBLAS_NUM_THREADS says otherwise): the workers fill the cores, and
// OpenBLAS makes its pool anew at every fork, each new thread spinning before it sleeps.
void tuneProgramForWorkers();

// The cores of this machine (at least 1), and the number of workers `workers` (0: one per core) stands for.
int cores();
int workerCount(int workers);

// How long the workers running at Ctrl-C may take to stop with what they have before they are killed.
constexpr std::chrono::seconds kInterruptGrace{2};

// Independent tasks 0..count-1, each in a forked process of its own (at most `workers` at a time,
// 0: one per core), its result a text handed to onDone(task, text) in this process as it arrives
// (a task that died without a complete result: onDone(task, nullopt)). Ctrl-C (the flag of an
// InterruptGuard the caller holds) starts no more tasks and passes SIGINT on to the running ones,
// whose results are still collected for kInterruptGrace; then the tasks still running are killed
// (onDone(task, nullopt)). Returns whether each task was started.
// onStart(task), when given, is called as each task is started.
std::vector<bool> runForked(long count, int workers, const std::function<std::string(long)>& task,
                            const std::function<void(long, std::optional<std::string>)>& onDone,
                            const std::function<void(long)>& onStart = {});

}  // namespace lfrc::cas
