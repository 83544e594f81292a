// A rigid body's placement and motion as the particle core reads it (the coupling places body
// particles by it; the `paper` model reads its angular velocity for Eq. 3's v_w).
#pragma once

#include "platform.h"

namespace strata {

/// A body's placement and motion for one step: x_i = centre + R o_i (o_i the particle's offset in
/// the body frame), v_i = v + omega x (R o_i). R is stored by rows.
struct BodyPose {
    Vec3 centre{0.0f, 0.0f, 0.0f};
    Vec3 row0{1.0f, 0.0f, 0.0f}, row1{0.0f, 1.0f, 0.0f}, row2{0.0f, 0.0f, 1.0f};
    Vec3 velocity{0.0f, 0.0f, 0.0f};
    Vec3 angularVelocity{0.0f, 0.0f, 0.0f};
};

STRATA_HD inline Vec3 Cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// The rigid bodies a dissolution step reads: each particle's body (-1 for none) and the
/// bodies' poses; both null while no body exists.
struct SolidBodies {
    const int32_t* body = nullptr;
    const BodyPose* poses = nullptr;
};

}  // namespace strata
