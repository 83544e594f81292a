// Shared bookkeeping of the hard cases: snapshot statistics, a monitored run that records what
// the solver did, and the report that turns checks into a verdict.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>

#include "src/common/csv_file.h"
#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/scene/scene_builder.h"
#include "src/validation/hard_cases.h"

namespace strata {

double TaitElasticEnergy(const SphParams& sph, double rho) {
    // p / rho'^2 = (1 / rho0) (B s^(gamma-2) - (B - p_b) s^-2) in s = rho' / rho0 wherever p > 0,
    // i.e. above rc = (1 - p_b / B)^(1/gamma); its antiderivative is G / rho0 with
    // G(s) = B s^(gamma-1) / (gamma-1) + (B - p_b) / s, and the clamp makes e flat below rc.
    const double B = sph.Stiffness(), pb = sph.backgroundPressure, gamma = sph.gamma;
    const double rc = B > pb ? std::pow(1.0 - pb / B, 1.0 / gamma) : 0.0;
    auto G = [&](double s) {
        s = std::max(s, rc);
        return B * std::pow(s, gamma - 1.0) / (gamma - 1.0) + (B - pb) / s;
    };
    return (G(rho / sph.restDensity) - G(1.0)) / sph.restDensity;
}

FluidStats MeasureFluid(const HostParticles& snap, const SphParams& sph, float zRef) {
    FluidStats s;
    const double rho0 = sph.restDensity, m = sph.particleMass;
    const double g = std::sqrt(double(Norm2(sph.gravity)));
    const float slack = 0.5f * sph.spacing;
    const Box& d = sph.domain;
    const bool hasDensity = snap.density.size() == snap.size();
    s.densityKnown = hasDensity;
    for (size_t i = 0; i < snap.size(); ++i) {
        const Vec4 x = snap.pos[i], v = snap.vel[i];
        const int kind = KindOf(x);
        const bool finite = std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) &&
                            std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
        if (kind == int(ParticleKind::Dissolved)) ++s.dissolved;
        if (kind != int(ParticleKind::Fluid)) {
            s.nonFinite += !finite;
            continue;
        }
        ++s.fluid;
        const float rho = hasDensity ? snap.density[i] : float(rho0);
        if (!finite || !std::isfinite(rho)) {
            ++s.nonFinite;
            continue;
        }
        // Periodic axes wrap: only the non-periodic ones bound the fluid.
        const bool outX = !sph.periodicX && (x.x < d.lo.x - slack || x.x > d.hi.x + slack);
        const bool outY = !sph.periodicY && (x.y < d.lo.y - slack || x.y > d.hi.y + slack);
        const bool outZ = x.z < d.lo.z - slack || x.z > d.hi.z + slack;
        s.outside += outX || outY || outZ;
        // rho = 0 is the engine's value before the first density pass: no information.
        s.densityKnown = s.densityKnown && rho > 0.0f;
        if (rho > 0.0f) {
            s.compression = std::max(s.compression, (rho - rho0) / rho0);
            s.deficit = std::max(s.deficit, (rho0 - rho) / rho0);
            s.meanCompression += std::max(0.0, (rho - rho0) / rho0);
            s.elastic += m * TaitElasticEnergy(sph, rho);
        }
        const double v2 = double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z;
        s.maxSpeed = std::max(s.maxSpeed, std::sqrt(v2));
        s.kinetic += 0.5 * m * v2;
        s.potential += m * g * (double(x.z) - zRef);
    }
    if (s.fluid > 0) s.meanCompression /= double(s.fluid);
    return s;
}

double RunRecord::EnergyGrowth() const {
    const double scale = std::fabs(potentialStart) > 0.0 ? std::fabs(potentialStart) : 1.0;
    return (energyMax - energyStart) / scale;
}

std::string RunTableHeader() {
    return "  run                 steps  t_s  dt_min..dt_max_s  max_speed_m_s  compression_max "
           "(at t_s)  compression_mean  deficit_max  energy_growth  status\n";
}

std::string RunRecord::Row() const {
    std::ostringstream s;
    s.precision(4);
    std::string name = label;
    name.resize(std::max<size_t>(name.size(), 18), ' ');
    s << "  " << name << "  " << steps << "  " << time << "  " << dtMin << ".." << dtMax << "  "
      << maxSpeed << "  " << worstCompression << " (" << worstCompressionTime << ")  "
      << worstMeanCompression << "  " << worstDeficit << "  " << EnergyGrowth() << "  ";
    if (threw) {
        s << "stopped: " << error;
    } else if (Clean()) {
        s << "finished";
    } else {
        s << "finished with " << nonFinite << " non-finite, fluid count changed by " << fluidChange
          << ", all particles by " << particleChange << ", " << outside << " outside the domain";
    }
    s << "\n";
    return s.str();
}

RunRecord RunMonitored(const std::string& label, const SimulationConfig& config,
                       const HostParticles& particles, double endTime,
                       const MonitorOptions& monitor) {
    RunRecord r;
    r.label = label;
    const long fluid0 = long(particles.Count(ParticleKind::Fluid));
    const long all0 = long(particles.size());
    r.fluid = size_t(fluid0);
    r.solid = particles.Count(ParticleKind::Solute) + particles.Count(ParticleKind::Boundary);
    bool haveEnergy = false;
    auto sample = [&](const Simulation& s) {
        HostParticles snap = s.Snapshot();
        const FluidStats f = MeasureFluid(snap, config.sph, monitor.zRef);
        r.samples += 1;
        if (f.compression > r.worstCompression) {
            r.worstCompression = f.compression;
            r.worstCompressionTime = s.time();
        }
        r.worstMeanCompression = std::max(r.worstMeanCompression, f.meanCompression);
        r.worstDeficit = std::max(r.worstDeficit, f.deficit);
        r.nonFinite = std::max(r.nonFinite, f.nonFinite);
        r.outside = std::max(r.outside, f.outside);
        r.fluidChange = std::max(r.fluidChange, std::labs(long(f.fluid) - fluid0));
        r.particleChange = std::max(r.particleChange, std::labs(long(snap.size()) - all0));
        // The reference needs the elastic energy, i.e. densities: the start of a run released
        // from rest moves by O(dt^2) in the one step it waits for them.
        if (!haveEnergy && f.densityKnown) {
            r.energyStart = r.energyMax = f.Total();
            r.potentialStart = f.potential;
            haveEnergy = true;
        }
        if (haveEnergy) {
            r.energyMax = std::max(r.energyMax, f.Total());
            r.energyEnd = f.Total();
        }
        r.dissolvedEnd = f.dissolved;
        if (monitor.onSample) monitor.onSample(s, snap, f);
        r.last = std::move(snap);
    };
    std::unique_ptr<Simulation> sim;
    try {
        sim = std::make_unique<Simulation>(config, particles);
        sample(*sim);
        double nextTime = monitor.sampleInterval;
        long lastSampleStep = 0;
        sim->AdvanceTo(endTime, [&](const Simulation& s) {
            const long steps = s.stats().steps;
            const bool due =
                !haveEnergy || (monitor.sampleSteps > 0
                                    ? steps - lastSampleStep >= monitor.sampleSteps
                                    : monitor.sampleInterval <= 0.0 || s.time() + 1e-9 >= nextTime);
            const bool stop = monitor.maxSteps > 0 && steps >= monitor.maxSteps;
            if (due || stop) {
                sample(s);
                lastSampleStep = steps;
                while (monitor.sampleInterval > 0.0 && nextTime <= s.time() + 1e-9)
                    nextTime += monitor.sampleInterval;
            }
            return !stop;
        });
        if (lastSampleStep != sim->stats().steps) sample(*sim);
    } catch (const Error& e) {
        r.threw = true;
        r.error = e.what();
        // The state the solver stopped in: what it holds is what a user would get.
        if (sim) sample(*sim);
    }
    if (sim) {
        const TimeStepStats& st = sim->stats();
        r.steps = st.steps;
        r.time = st.time;
        r.dtMin = st.dtMin;
        r.dtMax = st.dtMax;
        r.maxSpeed = st.maxSpeed;
    }
    return r;
}

ValidationResult HardCaseReport::ToResult(const ValidationOptions& options) const {
    ValidationResult r;
    r.name = name;
    std::ostringstream t;
    t << header;
    if (!runs.empty()) {
        t << RunTableHeader();
        for (const RunRecord& run : runs) t << run.Row();
    }
    int passed = 0;
    const HardCheck* headline = checks.empty() ? nullptr : &checks.front();
    t << "  checks:\n";
    for (const HardCheck& c : checks) {
        passed += c.pass;
        if (!c.pass && headline->pass) headline = &c;  // the verdict names the first failure
        // Counts print as integers, measurements with 4 significant digits.
        const bool count = c.value == std::floor(c.value) && std::fabs(c.value) < 1e9;
        t << "    " << (c.pass ? "ok   " : "FAIL ") << c.what << " = "
          << (count ? std::to_string(long(c.value)) : FormatNumber(c.value, 4)) << "  (target "
          << c.target << ")\n";
    }
    t << notes;
    r.table = t.str();
    r.pass = !checks.empty() && passed == int(checks.size());
    if (headline) {
        r.metric = headline->what;
        r.value = headline->value;
        r.target = headline->target + "; " + std::to_string(passed) + "/" +
                   std::to_string(checks.size()) + " checks pass";
    }
    for (char& c : r.metric)
        if (c == ' ') c = '_';
    if (!options.csvPath.empty()) {
        std::vector<std::vector<double>> rows;
        for (size_t i = 0; i < runs.size(); ++i) {
            const RunRecord& run = runs[i];
            rows.push_back({double(i), double(run.steps), run.time, run.dtMin, run.dtMax,
                            run.maxSpeed, run.worstCompression, run.worstMeanCompression,
                            run.worstDeficit, run.EnergyGrowth(), run.threw ? 1.0 : 0.0});
        }
        WriteCsv(options.csvPath,
                 "run,steps,time_s,dt_min_s,dt_max_s,max_speed_m_s,worst_compression,"
                 "worst_mean_compression,worst_deficit,energy_growth,threw",
                 rows);
    }
    return r;
}

void SetHardCaseSimSettings(SimSettings& sim) {
    sim.viscosity = kHardCaseViscosity;
    sim.artificialViscosity = 0.01;
    sim.dissolutionModel = DissolutionModel::Surface;
    sim.dissolutionRate = 0.1;
}

Heightfield MakeHeightfield(int width, int height, double cell,
                            const std::function<double(double, double)>& z) {
    Heightfield hf;
    hf.width = width;
    hf.height = height;
    hf.cellSizeX = hf.cellSizeY = cell;
    hf.z.resize(hf.CellCount());
    hf.valid.assign(hf.CellCount(), 1);
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col)
            hf.z[hf.Index(col, row)] = float(z(col * cell, (height - 1 - row) * cell));
    hf.sourceDataType = "Float32";
    return hf;
}

double WaterHammerCompression(const SphParams& sph, double speed) {
    return std::pow(1.0 + sph.gamma * speed / sph.soundSpeed, 1.0 / sph.gamma) - 1.0;
}

std::string DescribeParticleCounts(const SceneEstimate& counts) {
    std::ostringstream s;
    s << counts.fluid << " fluid + " << counts.solute << " erodible rock + " << counts.shell
      << " rock shell + " << counts.boundary << " wall particles";
    return s.str();
}

std::vector<double> DissolvedPerLayer(const HostParticles& snap, int layers, double voxelVolume) {
    std::vector<double> v(size_t(std::max(layers, 0)), 0.0);
    for (size_t i = 0; i < snap.size(); ++i)
        if (snap.dissolvedAt[i] >= 0.0f && snap.layer[i] >= 0 && snap.layer[i] < layers)
            v[size_t(snap.layer[i])] += voxelVolume;
    return v;
}

HardCaseReport MeasureHardCaseAtCiSize(const std::string& name) {
    const ValidationScene* s = FindValidationScene(name);
    if (!s || !s->measure) throw UsageError("validate", "'" + name + "' is not a hard case");
    ValidationOptions o;
    o.resolution = s->ciResolution;
    return s->measure(o);
}

}  // namespace strata
