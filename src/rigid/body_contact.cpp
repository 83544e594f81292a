// Body-body contact: sphere overlaps of two bodies' surface particles, found through cells of
// one spacing.
#include "src/rigid/body_contact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "src/common/error.h"

namespace strata {

ContactParams PairContact(const ContactParams& a, double particleMassA, const ContactParams& b,
                          double particleMassB) {
    ContactParams c;
    c.stiffness = std::min(a.stiffness, b.stiffness);
    c.tangentialStiffness = std::min(a.tangentialStiffness, b.tangentialStiffness);
    c.damping = 2.0 * std::sqrt(c.stiffness * std::min(particleMassA, particleMassB));
    c.friction = std::min(a.friction, b.friction);
    return c;
}

namespace {

using Cell = std::array<long long, 3>;

struct CellHash {
    size_t operator()(const Cell& c) const {
        return size_t(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
    }
};

Cell CellOf(const Eigen::Vector3d& x, double d) {
    return {std::llround(std::floor(x.x() / d)), std::llround(std::floor(x.y() / d)),
            std::llround(std::floor(x.z() / d))};
}

}  // namespace

PairWrench BodyPairWrench(const RigidBody& a, const RigidBody& b, const ContactParams& c) {
    const double d = a.spacing();
    if (std::fabs(b.spacing() - d) > 1e-9 * d)
        throw Error("rigid contact", "bodies of different spacings cannot touch");
    PairWrench out;
    // Cheap reject: the bounding spheres (particle centres within radius, plus d) apart.
    if ((a.centre - b.centre).norm() >= a.radius() + b.radius() + d) return out;
    std::unordered_map<Cell, std::vector<Eigen::Vector3d>, CellHash> cells;
    for (const uint32_t j : b.surfaceParticles()) {
        const Eigen::Vector3d x = b.ParticlePosition(j);
        cells[CellOf(x, d)].push_back(x);
    }
    const Eigen::Vector3d va = a.Velocity(), wa = a.AngularVelocity();
    const Eigen::Vector3d vb = b.Velocity(), wb = b.AngularVelocity();
    for (const uint32_t i : a.surfaceParticles()) {
        const Eigen::Vector3d xi = a.ParticlePosition(i);
        const Cell ci = CellOf(xi, d);
        for (long long u = -1; u <= 1; ++u)
            for (long long v = -1; v <= 1; ++v)
                for (long long w = -1; w <= 1; ++w) {
                    const auto it = cells.find({ci[0] + u, ci[1] + v, ci[2] + w});
                    if (it == cells.end()) continue;
                    for (const Eigen::Vector3d& xj : it->second) {
                        const Eigen::Vector3d r = xi - xj;
                        const double distance = r.norm();
                        if (distance >= d || distance <= 1e-12 * d) continue;
                        const Eigen::Vector3d n = r / distance;
                        const double delta = d - distance;
                        const Eigen::Vector3d p = 0.5 * (xi + xj);
                        const Eigen::Vector3d rel =
                            (va + wa.cross(p - a.centre)) - (vb + wb.cross(p - b.centre));
                        const double vn = rel.dot(n);
                        const double fn = c.stiffness * delta - c.damping * vn;
                        ++out.touching;
                        out.maxPenetration = std::max(out.maxPenetration, delta);
                        if (!(fn > 0.0)) continue;
                        const Eigen::Vector3d vt = rel - vn * n;
                        Eigen::Vector3d ft = -c.damping * vt;
                        const double limit = c.friction * fn, trial = ft.norm();
                        if (trial > limit) ft *= limit / trial;
                        const Eigen::Vector3d f = fn * n + ft;
                        out.onA.force += f;
                        out.onA.torque += (p - a.centre).cross(f);
                        out.onB.force -= f;
                        out.onB.torque -= (p - b.centre).cross(f);
                    }
                }
    }
    return out;
}

}  // namespace strata
