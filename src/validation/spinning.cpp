// spinning: paper Sec. 3.2 / Fig. 3, a rock bar spinning in still water under the `paper` model
// (Eq. 3-4 with the angular term v_w = omega x r of a rotating body, DissolvePaperAt): where its
// faces move into the water the rock dissolves before its mirror image where they move away.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cuda/body_coupling.h"
#include "src/common/error.h"
#include "src/validation/body_tank_scene.h"
#include "src/validation/validation.h"

namespace strata {

namespace {

constexpr float kTank = 0.5f;    // m: tank side and water depth
constexpr float kLength = 0.3f;  // m: the bar is kLength x kWidth x kHeight
constexpr float kWidth = 0.1f;
constexpr float kHeight = 0.1f;
constexpr float kOmega = 4.0f;  // rad/s about z: its ends move at 0.6 m/s
constexpr float kE0 = 0.01f;  // m^2/s^2, the bar's activation energy: about half of it goes in 1 s
constexpr double kDuration = 1.0;  // s
constexpr double kTarget = 0.5;    // of the decided mirror pairs, more than half leading first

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

/// The bar's particles by how the rock around them moves: on the vertical face nearest to
/// where each was, of outward normal n, the rock moves at u = omega z x o; the face moves into
/// the water there where u . n exceeds the speed at which it slides along itself,
/// |u - (u . n) n| (leading), away from it where -u . n does (trailing), and otherwise mostly
/// along itself (sliding: the bar's ends, whose 0.6 m/s is along them, the middles of its long
/// sides, the top and the bottom). Each leading particle at o = (x, y, z) has a trailing mirror
/// image at (x, -y, z), at the same radius: v_w's magnitude is the same at both, only its
/// direction against the water differs. A pair is decided when one of the two dissolved
/// before the other (or it alone); `leadingFirst` of the `decided` pairs went leading first.
struct FaceTally {
    int leading = 0, trailing = 0, sliding = 0, total = 0;  ///< dissolved, by group
    int pairs = 0, decided = 0, leadingFirst = 0;
};

/// A bar particle's lattice site: its offset from the bar's centre in half spacings (exact, so
/// the mirror images are found and classified alike whatever the float rounding).
using Site = std::array<long, 3>;

/// +1 leading, -1 trailing, 0 sliding for the particle at site o of a bar whose sites reach
/// +-half (the rock's velocity omega z x o, in site units: only its direction matters).
int FaceGroup(const Site& o, const Site& half) {
    const long gx = half[0] - std::labs(o[0]), gy = half[1] - std::labs(o[1]),
               gz = half[2] - std::labs(o[2]);
    if (gz < gx && gz < gy) return 0;  // the top or the bottom
    const bool xFace = gx <= gy;       // an edge (gx = gy) counts with the x faces
    const double ux = -double(o[1]), uy = double(o[0]);
    const double un = xFace ? ux * double(o[0] > 0 ? 1 : -1) : uy * double(o[1] > 0 ? 1 : -1);
    const double slide = std::fabs(xFace ? uy : ux);
    return un > slide ? 1 : (-un > slide ? -1 : 0);
}

FaceTally TallyFaces(const BodyTankScene& s, const HostParticles& h, Vec3 c) {
    auto site = [&](uint32_t id) {
        const Vec3 o = Xyz(s.particles.pos[id]) - c;
        return Site{std::lround(2.0f * o.x / s.spacing), std::lround(2.0f * o.y / s.spacing),
                    std::lround(2.0f * o.z / s.spacing)};
    };
    std::map<Site, uint32_t> bySite;
    Site half{0, 0, 0};
    for (uint32_t id : s.boxIds[0]) {
        const Site o = site(id);
        bySite[o] = id;
        for (int k = 0; k < 3; ++k) half[k] = std::max(half[k], std::labs(o[k]));
    }
    // When a particle dissolved; never: after every time of the run.
    auto gone = [&](uint32_t id) {
        return KindOf(h.pos[id]) == int(ParticleKind::Dissolved) ? double(h.dissolvedAt[id])
                                                                 : INFINITY;
    };
    FaceTally f;
    for (uint32_t id : s.boxIds[0]) {
        const Site o = site(id);
        const int group = FaceGroup(o, half);
        if (gone(id) < INFINITY) {
            ++f.total;
            (group > 0 ? f.leading : group < 0 ? f.trailing : f.sliding)++;
        }
        if (group <= 0) continue;
        const auto m = bySite.find(Site{o[0], -o[1], o[2]});
        if (m == bySite.end() || FaceGroup(m->first, half) != -1)
            throw Error("spinning", "a leading particle without its trailing mirror image");
        ++f.pairs;
        const double lead = gone(id), trail = gone(m->second);
        if (lead == trail) continue;
        ++f.decided;
        f.leadingFirst += lead < trail;
    }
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
    const FaceTally f = TallyFaces(s, RunHeldSpinning(s, c), c);
    const double share = f.decided > 0 ? double(f.leadingFirst) / double(f.decided) : 0.0;
    ValidationResult r;
    r.name = "spinning";
    r.metric = "leading_first_share";
    r.value = share;
    r.target =
        "> 1/2 of the decided mirror pairs (a leading particle and its trailing image) go "
        "leading first, over at least 8 decided pairs";
    r.pass = share > kTarget && f.decided >= 8;
    r.figures = {{"leading_first_share", share},
                 {"pairs", double(f.pairs)},
                 {"decided", double(f.decided)},
                 {"leading_dissolved", double(f.leading)},
                 {"trailing_dissolved", double(f.trailing)},
                 {"dissolved", double(f.total)},
                 {"bar_particles", double(s.boxIds[0].size())}};
    std::ostringstream t;
    t << "spinning: a " << kLength << " x " << kWidth << " x " << kHeight << " m rock bar ("
      << s.boxIds[0].size() << " particles, d = " << s.spacing << " m, E0 = " << kE0
      << " m^2/s^2) held spinning at " << kOmega << " rad/s about z mid-depth in a " << kTank
      << " m tank of still water, `paper` model, " << kDuration << " s\n";
    t << "  dissolved " << f.total << ": " << f.leading << " where a face moves into the water, "
      << f.trailing << " where one moves away, " << f.sliding
      << " where the rock slides along itself\n";
    t << "  of " << f.pairs << " leading particles and their trailing mirror images, " << f.decided
      << " pairs decided, " << f.leadingFirst << " leading first\n";
    r.table = t.str();
    return r;
}

}  // namespace strata
