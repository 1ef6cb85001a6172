#pragma once
// The model of an "sph.dynamics" run, built and checked from its config before anything runs
// (docs/sph.md): bodies of particles (region, spacing, material, initial velocity), method
// settings, symmetry planes, walls and rigid bodies, time and output control.
#include "ContactSurface.hpp"
#include "Kernel.hpp"
#include "ParticleSet.hpp"
#include "SymmetryPlanes.hpp"

#include "tyrelab/ConfigNode.hpp"
#include "tyrelab/Material.hpp"
#include "tyrelab/Parameters.hpp"
#include "tyrelab/Registry.hpp"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace tyrelab::sph {

struct SphSettings {
    KernelType kernel = KernelType::CubicSpline;
    // Smoothing (soil.md): kernel length H = CSLH h(t), h(t) = h0 (rho0/rho)^(1/3) keeps the
    // neighbour count; HMIN h0 <= H <= HMAX h0; h0 = the initial nearest-neighbour distance.
    double cslh = 1.2, hmin = 0.2, hmax = 2.0;
    bool gradientCorrection = false;
    double densityDiffusion = 0.0;  // delta of Molteni & Colagrossi (2009); 0: off
    double viscosityAlpha = 1.0, viscosityBeta = 2.0;  // Monaghan artificial viscosity
    bool artificialStress = false;
    double artificialStressEpsilon = 0.3, artificialStressExponent = 4.0;
    Vec3 gravity = Vec3::Zero();
    double gravityRamp = 0.0;  // gravity grows linearly from 0 over this time [s]
    double dampingAlpha = 0.0;                                      // mass-weighted damping [1/s]
    double dampingUntil = std::numeric_limits<double>::infinity();  // [s]
    double skin = 0.0;                                              // neighbour-list skin [m]
    double supportMargin = 0.0;  // of the lists compacted to the kernel supports [m] (SupportList.hpp)
    double cfl = 0.3;
    double endTime = 0.0;
    long long maxSteps = 0;
    double historyInterval = 0.0, fieldInterval = 0.0;  // fieldInterval 0: first and last state
    bool fields = true;
    bool finalParticlesCsv = false;  // particles.csv with the final state
};

struct Body {
    std::string name;
    std::shared_ptr<Material> material;
    std::size_t begin = 0, end = 0;  // its particles (contiguous)
    std::size_t historySize = 0;
    std::vector<double> history;     // historySize per particle, in particle order
    double spacing = 0.0, density = 0.0;
    double waveSpeed = 0.0;          // current, the largest over its particles
};

struct SphModel {
    ParticleSet particles;
    std::vector<Body> bodies;
    std::vector<SymmetryPlane> symmetry;
    std::vector<ContactSurface> surfaces;  // the walls, then the rigid bodies
    std::size_t walls = 0;
    SphSettings settings;

    static ParamSet params();
    static SphModel build(const ConfigNode& analysis, const Registry& registry);
};

}  // namespace tyrelab::sph
