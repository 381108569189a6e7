#include "lfrc/realize/cli/distributed.hpp"

#include <cstdio>
#include <cstdlib>

#include "lfrc/cas/error.hpp"
#include "lfrc/cas/interrupt.hpp"

#ifdef LFRC_WITH_MPI
#include <mpi.h>
#endif

namespace lfrc::cli {

bool startedByMpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr; }

const char* buildFeatures() {
#ifdef LFRC_WITH_MPI
    return " (MPI: realize's searches shared by the ranks under mpirun)";
#else
    return "";
#endif
}

#ifdef LFRC_WITH_MPI
namespace {
MPI_Op operationOf(realize::Distribution::Operation op) {
    switch (op) {
        case realize::Distribution::Operation::Minimum: return MPI_MIN;
        case realize::Distribution::Operation::Maximum: return MPI_MAX;
        case realize::Distribution::Operation::Sum: return MPI_SUM;
    }
    LFRC_ASSERT(false, "unknown reduction");
    return MPI_MIN;
}
}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
    if (!startedByMpirun()) return;
    MPI_Init(&argc, &argv);
    // mpirun cannot forward SIGINT: its Ctrl-C sends the ranks SIGTERM and, odls_base_sigkill_timeout
    // seconds later, SIGKILL. Both SIGTERM and SIGUSR1 (which `kill -USR1` of mpirun forwards at once)
    // are Ctrl-C here: each rank stops its share, and rank 0 prints the best so far.
    cas::InterruptGuard::alsoOn(SIGUSR1);
    cas::InterruptGuard::alsoOn(SIGTERM);
    distribution_ = std::make_shared<realize::Distribution>();
    MPI_Comm_rank(MPI_COMM_WORLD, &distribution_->rank);
    MPI_Comm_size(MPI_COMM_WORLD, &distribution_->size);
    // Rank 0 speaks for all (help, results, errors: the ranks compute the same).
    if (distribution_->rank != 0) {
        std::freopen("/dev/null", "w", stdout);
        std::freopen("/dev/null", "w", stderr);
    }
    distribution_->allReduce = [](std::vector<long>& values, realize::Distribution::Operation op) {
        MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_LONG, operationOf(op),
                      MPI_COMM_WORLD);
    };
    distribution_->broadcast = [](std::string& text, int root) {
        long length = static_cast<long>(text.size());
        MPI_Bcast(&length, 1, MPI_LONG, root, MPI_COMM_WORLD);
        text.resize(static_cast<std::size_t>(length));
        MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, root, MPI_COMM_WORLD);
    };
}

MpiSession::~MpiSession() {
    if (distribution_) MPI_Finalize();
}
#else
MpiSession::MpiSession(int&, char**&) {
    if (startedByMpirun())
        throw InputError(
            "started by mpirun, but this lfrc was built without MPI (libopenmpi-dev was not found when it was "
            "built): every rank would repeat the whole search; run it without mpirun");
}
MpiSession::~MpiSession() = default;
#endif

}  // namespace lfrc::cli
