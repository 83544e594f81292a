// Simulation: scene validation, the adaptive time step and the stability checks.
#include "simulation.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "../src/common/error.h"
#include "config_choices.h"
#include "cuda_runtime.h"

namespace strata {

void HostParticles::SortById() {
    std::vector<size_t> order(size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return id[a] < id[b]; });
    auto apply = [&](auto& v) {
        auto copy = v;
        for (size_t i = 0; i < order.size(); ++i) v[i] = copy[order[i]];
    };
    apply(pos);
    apply(vel);
    apply(activation);
    apply(energy);
    apply(layer);
    apply(dissolvedAt);
    apply(id);
    if (density.size() == order.size()) apply(density);
    if (pressure.size() == order.size()) apply(pressure);
}

PressureSolver ParsePressureSolver(const std::string& name, const std::string& key) {
    return ParseChoice(kPressureSolvers, name, key, "pressure solver");
}

const char* PressureSolverName(PressureSolver solver) {
    return ChoiceName(kPressureSolvers, solver, kPressureSolvers[0].name);
}

DissolutionModel ParseDissolutionModel(const std::string& name, const std::string& key) {
    return ParseChoice(kDissolutionModels, name, key, "dissolution model");
}

const char* DissolutionModelName(DissolutionModel model) {
    return ChoiceName(kDissolutionModels, model, kDissolutionModels[0].name);
}

size_t AvailableMemory(Backend backend) {
    if (backend == Backend::Cuda) return cuda_runtime::FreeMemory();
    // MemAvailable counts the page cache the kernel gives back on demand; free pages alone
    // (sysconf's _SC_AVPHYS_PAGES, the fallback) say a busy machine has a fraction of it.
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    size_t kib = 0;
    while (meminfo >> key >> kib) {
        if (key == "MemAvailable:") return kib * 1024;
        meminfo.ignore(256, '\n');
    }
    const long pages = sysconf(_SC_AVPHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    return pages > 0 && pageSize > 0 ? size_t(pages) * size_t(pageSize) : 0;
}

GridSpec MakeGrid(const SphParams& sph, const HostParticles& particles) {
    const float h = sph.supportRadius;
    Vec3 lo = sph.domain.lo, hi = sph.domain.hi;
    for (const Vec4& p : particles.pos) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    GridSpec g{};
    auto axis = [&](float& o, float& e, float& cell, int& n, float l, float u, bool periodic,
                    float dlo, float dhi, const char* name) {
        if (periodic) {
            if (l < dlo || u > dhi)
                throw Error("scene", std::string("particles outside the periodic ") + name +
                                         " range of the domain");
            o = dlo;
            e = dhi - dlo;
            n = int(std::floor(e / h));
            if (n < 3)
                throw Error("scene", std::string("periodic ") + name +
                                         " extent must be at least 3 support radii");
            cell = e / float(n);
        } else {
            o = l - 0.5f * h;
            e = (u - l) + h;
            n = std::max(1, int(std::ceil(e / h)));
            cell = h;
        }
    };
    axis(g.origin.x, g.extent.x, g.cellSize.x, g.nx, lo.x, hi.x, sph.periodicX, sph.domain.lo.x,
         sph.domain.hi.x, "x");
    axis(g.origin.y, g.extent.y, g.cellSize.y, g.ny, lo.y, hi.y, sph.periodicY, sph.domain.lo.y,
         sph.domain.hi.y, "y");
    axis(g.origin.z, g.extent.z, g.cellSize.z, g.nz, lo.z, hi.z, sph.periodicZ, sph.domain.lo.z,
         sph.domain.hi.z, "z");
    g.periodicX = sph.periodicX;
    g.periodicY = sph.periodicY;
    g.periodicZ = sph.periodicZ;
    const double cells = double(g.nx) * double(g.ny) * double(g.nz);
    if (cells > double(1u << 28))
        throw Error("scene", "neighbour grid of " + std::to_string(cells) +
                                 " cells is too large: shrink the domain or coarsen the spacing");
    return g;
}

namespace {
std::string Megabytes(size_t bytes) {
    std::ostringstream s;
    s.precision(1);
    s << std::fixed << double(bytes) / (1024.0 * 1024.0) << " MiB";
    return s.str();
}
}  // namespace

Simulation::Simulation(const SimulationConfig& config, const HostParticles& particles)
    : config_(config) {
    const SphParams& sph = config_.sph;
    if (particles.size() == 0) throw Error("scene", "no particles");
    if (particles.size() > size_t(std::numeric_limits<int>::max() / 2))
        throw Error("scene",
                    std::to_string(particles.size()) + " particles exceed the core's limit");
    if (!(sph.supportRadius > 0.0f) || !(sph.spacing > 0.0f))
        throw Error("scene", "particle spacing and support radius must be positive");
    // Above 1 the explicit step outruns the information it integrates: at 1.5 the hard-cfl-edge
    // scene finished without error but created ~20 % mechanical energy. Refused, not run.
    if (!(sph.cflNumber > 0.0f && sph.cflNumber <= 1.0f))
        throw Error("scene", "CFL number " + std::to_string(sph.cflNumber) +
                                 " is outside (0, 1]: the run would be unstable or wrong");
    totalCount_ = particles.size();
    for (const Vec4& p : particles.pos) {
        const int k = KindOf(p);
        fluidCount_ += k == int(ParticleKind::Fluid);
        solidCount_ += IsSolid(k);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw Error("scene", "a particle position is not finite");
    }
    grid_ = MakeGrid(sph, particles);
    const size_t need = EngineBytes(particles.size(), grid_.CellCount(), sph.solver,
                                    FaceFilterBeyondKernel(config_.dissolution, sph.supportRadius),
                                    config_.rigidBodies);
    const size_t have =
        config_.memoryLimitBytes ? config_.memoryLimitBytes : AvailableMemory(config_.backend);
    if (have > 0 && need > have)
        throw Error("scene", std::to_string(particles.size()) + " particles need " +
                                 Megabytes(need) + " on the " + BackendName(config_.backend) +
                                 " backend but only " + Megabytes(have) + " are available");

    EngineConfig ec;
    ec.solver = sph.solver;
    ec.dfsph = sph.dfsph;
    ec.constants.kernel = MakeKernelConstants(sph.supportRadius);
    ec.constants.rho0 = sph.restDensity;
    ec.constants.mass = sph.particleMass;
    ec.constants.stiffness = sph.Stiffness();
    ec.constants.gamma = sph.gamma;
    ec.constants.backgroundPressure = sph.backgroundPressure;
    ec.constants.c0 = sph.soundSpeed;
    ec.constants.alpha = sph.viscosityAlpha;
    ec.constants.viscosity = sph.viscosity;
    ec.constants.wallViscosity = sph.WallViscosity();
    ec.constants.boundaryVolume = sph.spacing * sph.spacing * sph.spacing;
    ec.constants.gravity = sph.gravity;
    ec.constants.domain = sph.domain;
    ec.constants.periodicX = sph.periodicX;
    ec.constants.periodicY = sph.periodicY;
    ec.constants.periodicZ = sph.periodicZ;
    ec.constants.forces = config_.forces;
    ec.grid = grid_;
    ec.dissolution = config_.dissolution;
    ec.riverColumns = config_.riverColumns;
    ec.riverInflowVelocity = config_.riverInflowVelocity;
    engine_ = config_.backend == Backend::Cuda ? MakeCudaEngine(ec, particles)
                                               : MakeCpuEngine(ec, particles);
}

std::string Simulation::Where() const {
    std::ostringstream s;
    s << "step " << stats_.steps << " (t = " << stats_.time << " s, " << fluidCount_ << " fluid + "
      << solidCount_ << " solid particles, " << BackendName(config_.backend) << ")";
    return s.str();
}

void Simulation::Step(double timeLimit) {
    const SphParams& sph = config_.sph;
    // Moving rock's colour field (phi_s for dissolution) changes with every step it moves.
    const bool movedRock = bodyCount_ > 0 && config_.dissolution.enabled;
    const StepProbe probe = engine_->PrepareStep(float(stats_.time), solidChanged_ || movedRock);
    if (!std::isfinite(probe.maxSpeed2) || !std::isfinite(probe.maxAccel2))
        throw Error("simulation", "non-finite velocity or acceleration at " + Where() +
                                      ": the scene is unstable (reduce the time step limits or "
                                      "raise the sound speed)");
    const float vmax = std::sqrt(probe.maxSpeed2);
    const float amax = std::sqrt(probe.maxAccel2);
    const float runaway = sph.runawaySpeed > 0.0f ? sph.runawaySpeed : 2.0f * sph.soundSpeed;
    if (vmax > runaway) {
        std::ostringstream s;
        s << "runaway velocity " << vmax << " m/s (limit " << runaway << ") at " << Where();
        throw Error("simulation", s.str());
    }
    const float h = sph.supportRadius;
    const bool dfsph = sph.solver == PressureSolver::Dfsph;
    // WCSPH: sound waves must not cross a support radius in a step. DFSPH has no sound speed:
    // the flow must not carry a particle more than C spacings (B&K 2017 Sec. 5, C = 0.4).
    float dt = dfsph ? (vmax > 0.0f ? sph.cflNumber * sph.spacing / vmax : sph.dtMax)
                     : sph.cflNumber * h / (sph.soundSpeed + vmax);
    if (amax > 0.0f) dt = std::min(dt, sph.forceNumber * std::sqrt(h / amax));
    // Explicit viscosity (laminar, artificial and wall): dt <= 0.125 h^2 / nu (Morris et al.
    // 1997).
    const float nu = std::max({sph.viscosity + sph.ArtificialViscosity(), sph.WallViscosity()});
    if (nu > 0.0f) dt = std::min(dt, 0.125f * h * h / nu);
    dt = std::min(dt, sph.dtMax);
    if (dt < sph.dtMin) {
        std::ostringstream s;
        s << "time step collapsed to " << dt << " s (max |a| = " << amax << " m/s^2) at "
          << Where();
        throw Error("simulation", s.str());
    }
    // The adaptive dt is recorded before a step is shortened to land on timeLimit.
    stats_.dtMin = stats_.steps == 0 ? dt : std::min(stats_.dtMin, dt);
    stats_.dtMax = std::max(stats_.dtMax, dt);
    // Land on timeLimit. DFSPH must not take a sliver of a last step: its density solve corrects
    // an error within one step, so its velocities scale as 1 / dt and a tiny dt would fling the
    // water; two near-equal steps replace a full one plus a sliver. (WCSPH keeps the plain
    // rule: its stirred-tank dissolution times, T95 in particular, move by several percent
    // with any perturbation of the step sequence, e.g. 0.4 % -> 8.8 % in `timestep`.)
    const double remaining = timeLimit - stats_.time;
    if (remaining > 0.0 && remaining <= double(dt))
        dt = float(remaining);
    else if (dfsph && remaining > 0.0 && remaining < 2.0 * double(dt))
        dt = float(0.5 * remaining);
    const StepOutcome outcome = engine_->FinishStep(dt, float(stats_.time));
    solidChanged_ = outcome.dissolvedAny;
    rockDissolvedSinceLabel_ = rockDissolvedSinceLabel_ || outcome.dissolvedAny;
    stats_.divergenceIterations += probe.divergenceIterations;
    stats_.densityIterations += outcome.densityIterations;
    stats_.maxDensityIterations = std::max(stats_.maxDensityIterations, outcome.densityIterations);
    stats_.unconvergedSolves += !probe.divergenceConverged + !outcome.densityConverged;
    stats_.clampedAtDomain += outcome.clampedAtDomain;
    stats_.time += dt;
    stats_.steps += 1;
    stats_.lastDt = dt;
    stats_.maxSpeed = std::max(stats_.maxSpeed, vmax);
}

void Simulation::AdvanceTo(double time, const std::function<bool(const Simulation&)>& onStep) {
    while (stats_.time < time - 1e-9) {
        Step(time);
        if (onStep && !onStep(*this)) break;
    }
}

void Simulation::AttachBodies(const std::vector<uint32_t>& ids, const std::vector<int32_t>& body,
                              const std::vector<Vec4>& offsets, int bodies) {
    if (config_.sph.solver == PressureSolver::Dfsph)
        throw Error("rigid bodies",
                    "bodies in the water need the wcsph solver: DFSPH's pressure "
                    "solves do not yet return their impulses to the bodies");
    if (bodies <= bodyCount_)
        throw Error("rigid bodies", "no new body: " + std::to_string(bodies) + " bodies, " +
                                        std::to_string(bodyCount_) + " attached");
    if (body.size() != ids.size() || offsets.size() != ids.size())
        throw Error("rigid bodies", "one body and one offset per particle id are needed (" +
                                        std::to_string(ids.size()) + " ids)");
    const size_t n = totalCount();
    std::vector<uint32_t> sorted = ids;
    std::sort(sorted.begin(), sorted.end());
    for (size_t k = 0; k < sorted.size(); ++k)
        if (sorted[k] >= n || (k > 0 && sorted[k] == sorted[k - 1]))
            throw Error("rigid bodies", "particle id " + std::to_string(sorted[k]) +
                                            " is out of range (" + std::to_string(n) +
                                            " particles) or listed twice");
    const std::vector<Vec4> at = engine_->PositionsById(ids);
    for (size_t k = 0; k < ids.size(); ++k) {
        if (body[k] < bodyCount_ || body[k] >= bodies)
            throw Error("rigid bodies", "body index " + std::to_string(body[k]) + " of particle " +
                                            std::to_string(ids[k]) + " is outside the new [" +
                                            std::to_string(bodyCount_) + ", " +
                                            std::to_string(bodies) + ")");
        if (!IsSolid(KindOf(at[k])))
            throw Error("rigid bodies", "particle " + std::to_string(ids[k]) + " of body " +
                                            std::to_string(body[k]) + " is not solid");
    }
    engine_->AttachBodies(ids, body, offsets, bodies);
    bodyCount_ = bodies;
}

void Simulation::SetBodyPoses(const std::vector<BodyPose>& poses) {
    if (poses.size() != size_t(bodyCount_))
        throw Error("rigid bodies", std::to_string(poses.size()) + " poses for " +
                                        std::to_string(bodyCount_) + " bodies");
    engine_->SetBodyPoses(poses);
}

RockComponentCounts Simulation::LabelRock() {
    const ComponentParams params =
        FaceConnectedRock(config_.dissolution.soluteSpacing, config_.sph.spacing);
    const float cell = std::min({grid_.cellSize.x, grid_.cellSize.y, grid_.cellSize.z});
    if (std::max(params.rockRadius, params.wallReach) > cell) {
        std::ostringstream s;
        s << "rock spacing " << config_.dissolution.soluteSpacing << " m is too coarse for the "
          << "neighbour grid's " << cell << " m cells: the rock's components need rock "
          << "neighbours within " << params.rockRadius << " m (rock spacing at most 1.67 x the "
          << "fluid spacing)";
        throw Error("rock components", s.str());
    }
    lastLabel_ = engine_->LabelRockComponents(params);
    if (lastLabel_.crowded > 0)
        throw Error("rock components", std::to_string(lastLabel_.crowded) +
                                           " rock particles have two rock neighbours on one side "
                                           "within " +
                                           std::to_string(params.rockRadius) +
                                           " m: the rock is not a lattice of its spacing");
    rockDissolvedSinceLabel_ = false;
    return lastLabel_;
}

RockComponents Simulation::RockLabels() {
    RockComponents c;
    c.labelById = engine_->RockLabelsById();
    if (c.labelById.empty()) return c;
    c.counts = lastLabel_;
    c.bodies = BodiesOf(c.labelById);
    return c;
}

SimulationState Simulation::SaveState() const {
    if (bodyCount_ > 0) throw Error("checkpoint", "scenes with rigid bodies cannot be saved yet");
    SimulationState s;
    s.stats = stats_;
    s.solidChanged = solidChanged_;
    s.rockDissolvedSinceLabel = rockDissolvedSinceLabel_;
    s.engine = engine_->SaveState();
    return s;
}

void Simulation::RestoreState(const SimulationState& state) {
    if (stats_.steps > 0 || bodyCount_ > 0)
        throw Error("checkpoint", "a state is restored into a fresh simulation only");
    engine_->RestoreState(state.engine);
    stats_ = state.stats;
    solidChanged_ = state.solidChanged;
    rockDissolvedSinceLabel_ = state.rockDissolvedSinceLabel;
}

HostParticles Simulation::Snapshot() const {
    HostParticles h = engine_->Download();
    h.SortById();
    return h;
}

}  // namespace strata
