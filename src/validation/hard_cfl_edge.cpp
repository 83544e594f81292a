// `hard-cfl-edge`: a coarse dam break whose surge hits the far wall, run with the CFL number at
// the edge of its range (0.8-1.0, against the 0.4 default). Each run must either stay stable
// (finite, density error and energy bounded) or stop with a strata::Error naming the step:
// a finished run with a wrong result is the one outcome that fails.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "src/common/format_number.h"
#include "src/scene/lattice.h"
#include "src/validation/dam_break_scene.h"
#include "src/validation/hard_cases.h"

namespace strata {

namespace {
constexpr float kColumn = 0.5f;  ///< L: the water column is L wide and 2L high

/// How a run ended, by the rule of this case.
enum class Outcome { Stable, StoppedWithError, SilentFailure };

/// True when the message names the step it stopped at ("step 123").
bool NamesTheStep(const std::string& message) {
    const size_t at = message.find("step ");
    return at != std::string::npos && at + 5 < message.size() &&
           std::isdigit(static_cast<unsigned char>(message[at + 5]));
}
}  // namespace

HardCaseReport MeasureHardCflEdge(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 10;
    const float L = kColumn, d = L / float(res);
    const DamBreakScene scene = MakeDamBreakScene(L, res, 3.0f * L, options.backend);
    const HostParticles& particles = scene.particles;
    SimulationConfig config = scene.config;
    // Viscous water on no-slip walls, as in `dam-break` but at Re = 55 (kHardCaseViscosity):
    // dam-break's Re = 3000 (nu = nu_b = 3.7e-4 m^2/s, alpha 0.01) created 11-29 % of E_pot at
    // L/d = 6, its wall layer being a tenth of a spacing there; nu = nu_b = 0.02 creates none
    // at any of the CFL numbers.
    config.sph.viscosity = config.sph.wallViscosity = kHardCaseViscosity;
    config.sph.viscosityAlpha = 0.01f;

    // The front reaches the far wall at t = 0.33 s; by 1 s the run-up has fallen back.
    const double endTime = 1.0;
    std::vector<float> cfls = {0.4f, 0.8f, 0.9f, 1.0f};
    // Past the limit: at 1.5 this scene used to finish without error but with ~20 % energy
    // created, so the core now refuses a CFL number above 1 before running.
    const float pastLimit = 1.5f;
    if (options.cfl > 0.0f) cfls = {0.4f, options.cfl};
    cfls.push_back(pastLimit);
    HardCaseReport rep;
    rep.name = "hard-cfl-edge";
    std::ostringstream n;
    for (float cfl : cfls) {
        SimulationConfig c = config;
        c.sph.cflNumber = cfl;
        MonitorOptions m;
        m.sampleInterval = 0.02;
        rep.runs.push_back(RunMonitored("cfl " + FormatNumber(cfl, 2), c, particles, endTime, m));
        const RunRecord& run = rep.runs.back();
        // Stable: finished clean, no energy created (a dam break released from rest only
        // dissipates kinetic + potential + elastic energy; 1 % of E_pot allows for round-off
        // and time-step error: an unstable step pumps in tens of percent), and the bulk density
        // error of WCSPH at Mach ~0.1, of order M^2, within 1 %. The single worst particle is
        // reported, not required: where the surge slams into the wall it is compressed by the
        // water hammer, of order vmax / c0 (5-10 % here at every CFL number, the reference's
        // included).
        const bool stable =
            run.Clean() && run.EnergyGrowth() <= 0.01 && run.worstMeanCompression <= 0.01;
        const Outcome o = stable                                 ? Outcome::Stable
                          : run.threw && NamesTheStep(run.error) ? Outcome::StoppedWithError
                                                                 : Outcome::SilentFailure;
        const bool refused = run.threw && run.error.find("outside (0, 1]") != std::string::npos;
        const char* what = o == Outcome::Stable ? "stable"
                           : o == Outcome::StoppedWithError
                               ? "stopped with an error naming the step"
                           : refused ? "refused before running"
                                     : "finished with a wrong result";
        const double ceiling = cfl * c.sph.supportRadius / c.sph.soundSpeed;
        n << "  cfl " << cfl << ": " << what << "; largest dt " << run.dtMax
          << " s = " << run.dtMax / ceiling << " of the CFL ceiling C h / c0 = " << ceiling
          << " s\n";
        const double hammer = WaterHammerCompression(c.sph, run.maxSpeed);
        n << "    worst particle compression " << run.worstCompression
          << ", water hammer at vmax through Tait (1 + gamma vmax / c0)^(1/gamma) - 1 = " << hammer
          << "\n";
        if (cfl == pastLimit) {
            rep.Check("cfl 1.5 refused before running", refused, "1 (a clear error, no run)",
                      refused);
        } else if (cfl == 0.4f) {
            rep.Check("cfl 0.4 (reference) stable", stable, "1 (the scene itself is sound)",
                      stable);
        } else {
            rep.Check("cfl " + FormatNumber(cfl, 2) + " stable or stopped with a clear error",
                      o != Outcome::SilentFailure, "1 (never a silent wrong result)",
                      o != Outcome::SilentFailure);
        }
    }
    std::ostringstream t;
    t << "hard-cfl-edge: dam break, column " << L << " x " << 2 * L << " m in a " << 3 * L
      << " m tank, L/d = " << res << " (spacing " << d << " m), "
      << particles.Count(ParticleKind::Fluid) << " fluid + "
      << particles.Count(ParticleKind::Boundary)
      << " wall particles, c0 = " << config.sph.soundSpeed << " m/s, " << endTime << " s, device "
      << DeviceDescription(options.backend) << "\n";
    rep.header = t.str();
    rep.notes = n.str();
    return rep;
}

}  // namespace strata
