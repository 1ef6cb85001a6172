#pragma once
// The two pair passes of a step (docs/sph.md, "Method", steps 1 and 3) over half neighbour
// lists compacted to the kernel supports (SupportList.hpp): each pair within the support is
// evaluated once and gives both particles their terms (antisymmetric kernel gradient,
// grad_j W_ji = -grad_i W_ij), summed deterministically for a given thread count
// (PairSchedule.hpp, planned on the neighbour lists the compacted ones are subsets of).
#include "PairRecords.hpp"
#include "PairSchedule.hpp"
#include "SphModel.hpp"
#include "SupportList.hpp"

namespace tyrelab::sph {

// Momentum equation at x_n: fills p.a (without gravity and contacts), p.viscousPower and
// p.neighbours; returns the number of particle-neighbour interactions (both sides of a pair).
double forcePass(ParticleSet& p, const ForceRecords& q, const SupportList& list, const PairSchedule& schedule,
                 SlotSums& sums, const SphSettings& s);

// Velocity gradient on the mid-step positions (with the gradient correction if asked) and
// the density-diffusion term: fills p.L and p.densityDiffusion.
void ratePass(ParticleSet& p, const RateRecords& q, const SupportList& list, const PairSchedule& schedule,
              SlotSums& sums, const SphSettings& s);

}  // namespace tyrelab::sph
