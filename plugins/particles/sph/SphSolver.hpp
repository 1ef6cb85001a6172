#pragma once
// Time integration of an SphModel by central differences (docs/sph.md, "Method"):
//   a_n       = momentum equation at x_n (stress, artificial viscosity and stress, gravity,
//               contacts), velocities of the last half step
//   v_n+1/2   = v_n-1/2 + dt a_n (mass-weighted damping implicit in v)
//   x_n+1     = x_n + dt v_n+1/2
//   L_n+1/2   = SPH velocity gradient of v_n+1/2 on the mid-step positions
//   rho_n+1   = rho_n exp(-dt tr L) (continuity), F_n+1 = cay(L dt) F_n rescaled to det F = rho0/rho,
//   sigma_n+1 = material update on batches of particles (L, dt, F), H from rho
//   dt        = cfl min H / (c + |v|)
// The two pair passes visit each pair once (half lists, PairPasses.hpp) with OpenMP and sum
// per thread in a fixed order, and so do the sums over particles (OrderedSum.hpp). Two runs on
// the same number of threads are identical; other thread counts differ by rounding.
#include "NeighbourList.hpp"
#include "PairRecords.hpp"
#include "PairSchedule.hpp"
#include "SphModel.hpp"
#include "SupportList.hpp"

namespace tyrelab::sph {

struct SphEnergies {
    double kinetic = 0.0, internal = 0.0, viscous = 0.0, damping = 0.0, external = 0.0;
};

struct SphStatistics {
    long long rebuilds = 0;
    long long compactions = 0;  // of the lists to the kernel supports (SupportList.hpp), at most two per step
    double interactions = 0.0;  // pairs within the kernel support summed over the force passes
    double particleSteps = 0.0;
};

class SphSolver {
public:
    explicit SphSolver(SphModel& model);

    void step();
    double time() const { return time_; }
    double timeStep() const { return dt_; }
    long long steps() const { return steps_; }
    const SphEnergies& energies() const { return energies_; }
    const SphStatistics& statistics() const { return stats_; }
    const NeighbourList& neighbours() const { return list_; }

private:
    void rebuild();
    bool listStillValid() const;
    void forces();
    void rates();
    void compactLists(PairPoints at);
    void updateMaterials();
    void spreadWaveSpeeds();
    void nextTimeStep();

    SphModel& m_;
    NeighbourList list_;
    SupportList support_;
    std::vector<Vec3> builtAt_;  // positions at the last rebuild
    double time_ = 0.0, dt_ = 0.0, dtPrevious_ = 0.0;
    long long steps_ = 0;
    SphEnergies energies_;
    SphStatistics stats_;
    struct Chunk {
        std::size_t body, begin, end;
    };
    std::vector<Chunk> chunks_;
    std::vector<double> chunkWaveSpeed_;
    PairSchedule schedule_;
    SlotSums forceSums_, rateSums_;
    ForceRecords forceRecords_;
    RateRecords rateRecords_;
};

}  // namespace tyrelab::sph
