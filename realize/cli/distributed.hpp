// The program under mpirun: MPI initialized once, the searches of `realize` shared by the ranks
// (realize::Distribution), the results printed by rank 0. Without MPI support in the build, a run
// under mpirun is refused rather than repeated on every rank.
#pragma once
#include <memory>

#include "lfrc/realize/driver/search.hpp"

namespace lfrc::cli {

class MpiSession {
public:
    MpiSession(int& argc, char**& argv);  // MPI_Init when started by mpirun
    ~MpiSession();                        // MPI_Finalize
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    // The ranks as a search distribution; nullptr when not under mpirun.
    std::shared_ptr<const realize::Distribution> distribution() const { return distribution_; }
    bool primary() const { return !distribution_ || distribution_->rank == 0; }  // the rank that prints

private:
    std::shared_ptr<realize::Distribution> distribution_;
};

// " (MPI: realize's searches shared by the ranks under mpirun)" or "" (for --version).
const char* buildFeatures();

// Whether the environment says this process was started by mpirun (Open MPI, or a PMI launcher).
bool startedByMpirun();

}  // namespace lfrc::cli
