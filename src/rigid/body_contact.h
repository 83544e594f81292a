// Contact between two rigid bodies: their particles touch as spheres of one spacing.
#pragma once

#include "src/rigid/contact.h"
#include "src/rigid/rigid_body.h"
#include "src/rigid/wrench.h"

namespace strata {

/// The wrenches two touching bodies exert on each other (on a, and on b: the opposite force).
struct PairWrench {
    Wrench onA, onB;
    int touching = 0;             ///< particle pairs in contact
    double maxPenetration = 0.0;  ///< deepest overlap of two particles (m)
};

/// The stiffer bodies' contact softened to the pair: the smaller stiffnesses and friction of
/// the two (a light piece landing on a heavy one is stopped by the light one's spring, as on
/// the ground), damping 2 sqrt(k m) with the smaller particle mass (critical for it).
ContactParams PairContact(const ContactParams& a, double particleMassA, const ContactParams& b,
                          double particleMassB);

/// Two bodies' surface particles (RigidBody::surfaceParticles) as spheres of diameter d (the
/// bodies' common spacing): where particle i of a and j of b are closer than d they overlap by
/// delta = d - |x_i - x_j| along n = (x_i - x_j) / |x_i - x_j|, and at their midpoint p
///   f_n = max(0, k delta - c v_n),  f_t = -c v_t, capped at |f_t| <= mu f_n,
/// with v_n, v_t the parts of the relative velocity v_a(p) - v_b(p) along and across n: the
/// ground's spring-damper of ContactWrench without its tangential spring (a pair's particles
/// change as the bodies slide; the ground's springs live on one body's particles). Each pair's
/// force acts on a and its opposite on b, so the pair conserves momentum. Summed in a's surface
/// order, then b's (the same bits for the same state). Throws strata::Error when the spacings
/// differ.
PairWrench BodyPairWrench(const RigidBody& a, const RigidBody& b, const ContactParams& c);

}  // namespace strata
