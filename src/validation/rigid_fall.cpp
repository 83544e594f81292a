// rigid-fall: a tumbling rock block released in air lands on the floor and comes to rest.
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "src/common/csv_file.h"
#include "src/rigid/rigid_world.h"
#include "src/validation/validation.h"

namespace strata {

namespace {

constexpr double kG = 9.81;
constexpr double kDensity = 2500.0;  // kg/m^3, sandstone
constexpr double kLength = 1.2;      // m: the block is 1.2 x 0.8 x 0.4
constexpr double kDrop = 2.0;        // m from the block's lowest point to the floor
constexpr double kFriction = 0.6;
constexpr double kDuration = 6.0;    // s
constexpr double kOuterStep = 5e-3;  // s: the SPH core's largest step, what a coupling would take

/// The block: `resolution` particles along its length, turned 25 degrees about x and 15 about y,
/// its lowest particle face kDrop above z = 0, spinning at (1, -0.5, 2) rad/s.
RigidBody MakeBlock(int resolution) {
    const int nx = resolution, ny = std::max(1, 2 * resolution / 3),
              nz = std::max(1, resolution / 3);
    const double d = kLength / resolution;
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(25.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(15.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()))
                                     .toRotationMatrix();
    std::vector<Eigen::Vector3d> points;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                points.push_back(turn * (d * Eigen::Vector3d(i + 0.5 - 0.5 * nx, j + 0.5 - 0.5 * ny,
                                                             k + 0.5 - 0.5 * nz)));
    double lowest = 0.0;
    for (const Eigen::Vector3d& p : points) lowest = std::min(lowest, p.z() - 0.5 * d);
    for (Eigen::Vector3d& p : points) p.z() += kDrop - lowest;
    RigidBody body(points, d, kDensity);
    body.SetVelocity(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, -0.5, 2.0));
    return body;
}

/// The fall as sampled at the end of every outer step.
struct FallRecord {
    std::vector<std::vector<double>>
        rows;                    ///< time, centre z, kinetic energy, penetration, touching
    double firstContact = -1.0;  ///< end of the outer step of the first touch (s)
    double freeFallError = 0.0;  ///< largest |z - (z0 - g t^2 / 2)| before it (m)
    double fallEnergy = 0.0;     ///< potential released from the start to rest, plus the spin (J)
    double keRatio = 0.0;        ///< kinetic energy at the end over fallEnergy
    double restTime = 0.0;       ///< from then on the kinetic energy stays below 1e-3 of fallEnergy
};

/// Advances `world` (one body, released at t = 0) for kDuration in steps of kOuterStep.
FallRecord RecordFall(RigidWorld& world) {
    const RigidBody& b = world.body(0);
    const double z0 = b.centre.z(), ke0 = b.KineticEnergy();
    FallRecord f;
    const long steps = long(std::llround(kDuration / kOuterStep));
    for (long s = 1; s <= steps; ++s) {
        world.Advance(kOuterStep);
        const double t = double(s) * kOuterStep;
        if (f.firstContact < 0.0) {
            if (world.deepestPenetration(0) > 0.0) {  // touched at some sub-step of this step
                f.firstContact = t;
            } else {
                // Still in free fall: the centre against z0 - g t^2 / 2 (first order in the
                // sub-step: symplectic Euler falls h g t / 2 further).
                f.freeFallError =
                    std::max(f.freeFallError, std::fabs(b.centre.z() - (z0 - 0.5 * kG * t * t)));
            }
        }
        const ContactReport& c = world.lastContact(0);
        f.rows.push_back(
            {t, b.centre.z(), b.KineticEnergy(), c.maxPenetration, double(c.touching)});
    }
    f.fallEnergy = b.mass() * kG * (z0 - b.centre.z()) + ke0;
    f.keRatio = f.rows.back()[2] / f.fallEnergy;
    f.restTime = kDuration;
    for (size_t s = f.rows.size(); s-- > 0 && f.rows[s][2] < 1e-3 * f.fallEnergy;)
        f.restTime = f.rows[s][0];
    return f;
}

std::string FallTable(const RigidWorld& world, const FallRecord& f) {
    const RigidBody& b = world.body(0);
    const ContactParams& contact = world.contact(0);
    const double d = b.spacing();
    // Which face it rests on: the axis of the largest moment is the block's thinnest.
    const double thinUp = std::fabs((b.orientation * Eigen::Vector3d::UnitZ()).z());
    std::ostringstream t;
    t << "rigid-fall: a " << kLength << " x " << 2 * kLength / 3 << " x " << kLength / 3
      << " m block of " << b.size() << " particles (d = " << d << " m, " << kDensity << " kg/m^3, "
      << b.mass() << " kg), tilted and spinning, dropped " << kDrop
      << " m onto the floor (mu = " << kFriction << ")\n";
    t << "  contact: k = " << contact.stiffness << " N/m, k_t = " << contact.tangentialStiffness
      << " N/m, c = " << contact.damping << " N s/m per particle; stable sub-step "
      << StableContactStep(contact, b.particleMass()) << " s, " << world.substeps()
      << " sub-steps in " << kDuration << " s\n";
    t << "  first contact at t = " << f.firstContact << " s (free fall off by at most "
      << f.freeFallError << " m); deepest penetration " << world.deepestPenetration(0) / d
      << " d, at any sub-step\n";
    t << "  at t = " << kDuration << " s: kinetic energy " << f.keRatio << " of the fall's "
      << f.fallEnergy << " J (below 1e-3 from t = " << f.restTime << " s), penetration "
      << world.lastContact(0).maxPenetration / d << " d, " << world.lastContact(0).touching
      << " particles touching, thin axis " << std::acos(std::min(1.0, thinUp)) * 180.0 / M_PI
      << " degrees from vertical\n";
    return t.str();
}

}  // namespace

ValidationResult RunRigidFall(const ValidationOptions& options) {
    const int resolution = options.resolution > 0 ? options.resolution : 12;
    RigidBody block = MakeBlock(resolution);
    const double d = block.spacing();
    // The fastest particle at impact: the fall's speed plus the spin's at the body's radius.
    const double impact =
        std::sqrt(2.0 * kG * kDrop) + block.AngularVelocity().norm() * block.radius();
    RigidWorld world(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG));
    world.Add(block, DesignContact(block, impact, kG, kFriction));
    const FallRecord f = RecordFall(world);
    const double penetration = world.lastContact(0).maxPenetration;
    const double deepest = world.deepestPenetration(0);

    ValidationResult r;
    r.name = "rigid-fall";
    r.metric = "rest_ke_ratio";
    r.value = f.keRatio;
    r.target = "< 0.001 with penetration never deeper than d/2";
    r.pass = f.keRatio < 1e-3 && deepest < 0.5 * d;
    r.figures = {{"ke_ratio", f.keRatio},
                 {"penetration_over_d", penetration / d},
                 {"max_penetration_over_d", deepest / d},
                 {"rest_time", f.restTime},
                 {"first_contact", f.firstContact},
                 {"free_fall_error", f.freeFallError},
                 {"substeps", double(world.substeps())}};
    r.table = FallTable(world, f);
    if (options.backend != Backend::Cpu)
        r.table += "  (rigid bodies are host code: the device does not change this check)\n";
    if (!options.csvPath.empty())
        WriteCsv(options.csvPath, "time_s,centre_z_m,kinetic_energy_J,penetration_m,touching",
                 f.rows);
    return r;
}

}  // namespace strata
