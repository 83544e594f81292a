// spinning: paper Sec. 3.2 / Fig. 3, a rock bar spinning in still water under the `paper` model
// (Eq. 3-4): measured against the bar's own velocity (v_s + v_w = omega x r, SolidVelocityAt),
// the faces moving into the water dissolve first.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cuda/body_coupling.h"
#include "src/validation/body_tank_scene.h"
#include "src/validation/validation.h"

namespace strata {

namespace {

constexpr float kTank = 0.5f;    // m: tank side and water depth
constexpr float kLength = 0.3f;  // m: the bar is kLength x kWidth x kHeight
constexpr float kWidth = 0.1f;
constexpr float kHeight = 0.1f;
constexpr float kOmega = 4.0f;     // rad/s about z: its ends move at 0.6 m/s
constexpr float kE0 = 0.002f;      // m^2/s^2, the bar's activation energy
constexpr double kDuration = 1.0;  // s
constexpr double kTarget = 0.5;    // leading faces' share of the dissolved: more than trailing

/// The bar's pose at time t: turned by omega t about z through its centre c.
BodyPose SpinPose(Vec3 c, float t) {
    const float a = kOmega * t, ca = std::cos(a), sa = std::sin(a);
    BodyPose p;
    p.centre = c;
    p.row0 = {ca, -sa, 0.0f};
    p.row1 = {sa, ca, 0.0f};
    p.row2 = {0.0f, 0.0f, 1.0f};
    p.angularVelocity = {0.0f, 0.0f, kOmega};
    return p;
}

/// The bar (s.boxes[0], centre c) held spinning for kDuration: its pose follows omega t after
/// every step (prescribed, as the paper's; the water's torque is not fed back). The final state.
HostParticles RunHeldSpinning(const BodyTankScene& s, Vec3 c) {
    Simulation sim(s.config, s.particles);
    AttachBoxAsBody(sim, s, 0, c);
    sim.SetBodyPoses({SpinPose(c, 0.0f)});
    while (sim.time() < kDuration - 1e-9) {
        sim.Step(kDuration);
        sim.SetBodyPoses({SpinPose(c, float(sim.time()))});
    }
    return sim.Snapshot();
}

/// The bar's dissolved particles by face: `total` of them, from leading and trailing vertical
/// faces, or `flat` (the top, the bottom, a face's middle line); of the `early` first to go
/// from the vertical faces, `earlyLeading` from leading ones.
struct FaceTally {
    int leading = 0, trailing = 0, flat = 0, total = 0;
    size_t early = 0;
    int earlyLeading = 0;
};

/// Each dissolved particle of the bar (centre c) in `h` by the face of the bar nearest to where
/// it was: on a vertical face of outward normal n the rock moves at omega (z x o) . n, into the
/// water where that is positive (a leading face): on x = +-a where o.x o.y < 0, on y = +-a
/// where o.x o.y > 0. Top and bottom move along themselves: neither.
FaceTally TallyFaces(const BodyTankScene& s, const HostParticles& h, Vec3 c) {
    const Box& b = s.boxes[0];
    const Vec3 half = 0.5f * (b.hi - b.lo) - 0.5f * Vec3{s.spacing, s.spacing, s.spacing};
    FaceTally f;
    std::vector<std::pair<float, int>> order;  // (dissolution time, +1 leading / -1 trailing)
    for (uint32_t id : s.boxIds[0]) {
        if (KindOf(h.pos[id]) != int(ParticleKind::Dissolved)) continue;
        ++f.total;
        const Vec3 o = Xyz(s.particles.pos[id]) - c;
        const float gx = half.x - std::fabs(o.x), gy = half.y - std::fabs(o.y),
                    gz = half.z - std::fabs(o.z);
        const float q = o.x * o.y;
        if (gz < gx && gz < gy) {
            ++f.flat;
        } else if (q == 0.0f) {
            ++f.flat;  // a face's middle line: moves along it
        } else {
            const bool leads = gx <= gy ? q < 0.0f : q > 0.0f;
            (leads ? f.leading : f.trailing)++;
            order.emplace_back(h.dissolvedAt[id], leads ? 1 : -1);
        }
    }
    // The earlier half of those, by the time each went (ties by id order: stable).
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    f.early = order.size() / 2;
    for (size_t k = 0; k < f.early; ++k) f.earlyLeading += order[k].second > 0;
    return f;
}

}  // namespace

ValidationResult RunSpinning(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 16;
    const float mid = 0.5f * kTank;
    const Box bar{{mid - 0.5f * kLength, mid - 0.5f * kWidth, mid - 0.5f * kHeight},
                  {mid + 0.5f * kLength, mid + 0.5f * kWidth, mid + 0.5f * kHeight}};
    BodyTankScene s = MakeBodyTankScene(kTank, kTank, kTank, res, {bar}, options.backend);
    s.config.dissolution.enabled = true;
    s.config.dissolution.model = DissolutionModel::Paper;
    for (uint32_t id : s.boxIds[0]) s.particles.activation[id] = kE0;
    const Box& b = s.boxes[0];
    const Vec3 c = 0.5f * (b.lo + b.hi);
    const auto [leading, trailing, flat, total, early, earlyLeading] =
        TallyFaces(s, RunHeldSpinning(s, c), c);
    const double earlyShare = early > 0 ? double(earlyLeading) / double(early) : 0.0;
    const double share =
        leading + trailing > 0 ? double(leading) / double(leading + trailing) : 0.0;
    ValidationResult r;
    r.name = "spinning";
    r.metric = "leading_share";
    r.value = share;
    r.target =
        "> 1/2 of the vertical faces' dissolved particles from leading faces, and of the "
        "earlier half of them";
    r.pass = share > kTarget && earlyShare > kTarget && leading + trailing >= 8;
    r.figures = {{"leading_share", share},     {"early_leading_share", earlyShare},
                 {"leading", double(leading)}, {"trailing", double(trailing)},
                 {"dissolved", double(total)}, {"bar_particles", double(s.boxIds[0].size())}};
    std::ostringstream t;
    t << "spinning: a " << kLength << " x " << kWidth << " x " << kHeight << " m rock bar ("
      << s.boxIds[0].size() << " particles, d = " << s.spacing << " m, E0 = " << kE0
      << " m^2/s^2) held spinning at " << kOmega << " rad/s about z mid-depth in a " << kTank
      << " m tank of still water, `paper` model, " << kDuration << " s\n";
    t << "  dissolved " << total << ": " << leading << " from leading faces, " << trailing
      << " from trailing, " << flat << " from the top, bottom or a face's middle line; of the "
      << early << " earliest from the vertical faces " << earlyLeading << " leading\n";
    r.table = t.str();
    return r;
}

}  // namespace strata
