// strata_cube_film_probe: the buoyancy validation's heavy cube (2500 kg/m^3, 0.1875 m) released
// just above the floor of its tank; where it comes to rest, and what holds it there: the water
// under it (how many particles, how high, at what pressure), the water's vertical force on it
// against its submerged weight, and the floor contact's share. Not a test (issue 16).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "src/rigid/fluid_coupling.h"
#include "src/validation/body_tank_scene.h"

using namespace strata;

int main(int argc, char** argv) {
    CLI::App app{"release the heavy cube near the tank's floor and see what it rests on"};
    int res = 12;
    float cube = 0.1875f, lift = 1.0f, time = 1.0f;
    double density = 2500.0;
    app.add_option("--resolution", res, "particles per 0.5 m of depth");
    app.add_option("--cube", cube, "edge (m)");
    app.add_option("--lift", lift, "released this many spacings above the floor");
    app.add_option("--time", time, "simulated seconds");
    app.add_option("--density", density, "kg/m^3");
    CLI11_PARSE(app, argc, argv);
    const float d = 0.5f / float(res), lo = 0.5f * (1.0f - cube), z0 = lift * d;
    const BodyTankScene s =
        MakeBodyTankScene(1.0f, 1.0f, 0.5f, res,
                          {Box{{lo, lo, z0}, {lo + cube, lo + cube, z0 + cube}}}, Backend::Cpu);
    std::vector<Eigen::Vector3d> points;
    for (uint32_t id : s.boxIds[0]) {
        const Vec4& x = s.particles.pos[id];
        points.emplace_back(x.x, x.y, x.z);
    }
    const double g = 9.81;
    const RigidBody body(points, s.spacing, density);
    RigidWorld world(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -g));
    world.Add(body, DesignContact(body, 1.0, g, 0.6));
    Simulation sim(s.config, s.particles);
    FluidCoupling coupling(sim, world, s.boxIds);
    const RigidBody& b = world.body(0);
    const Box& box = s.boxes[0];
    const double area = double(box.hi.x - box.lo.x) * double(box.hi.y - box.lo.y);
    const double volume = area * double(box.hi.z - box.lo.z);
    double next = 0.0, fz = 0.0, n = 0.0;
    coupling.AdvanceTo(time, [&] {
        if (sim.time() > time - 0.25) fz += coupling.fluidWrenches()[0].force.z(), n += 1;
        if (sim.time() + 1e-9 < next) return true;
        next += 0.1;
        double zmin = 1e30;
        for (size_t i = 0; i < b.size(); ++i) zmin = std::min(zmin, b.ParticlePosition(i).z());
        std::printf("t %.2f bottom face %.3f d up, v_z %.4f m/s\n", sim.time(),
                    (zmin - 0.5 * d) / d, b.Velocity().z());
        return true;
    });
    // The water under the cube's footprint and below its bottom particles.
    const HostParticles h = sim.Snapshot();
    double zmin = 1e30;
    for (size_t i = 0; i < b.size(); ++i) zmin = std::min(zmin, b.ParticlePosition(i).z());
    const double x0 = b.centre.x() - 0.5 * (box.hi.x - box.lo.x);
    const double y0 = b.centre.y() - 0.5 * (box.hi.y - box.lo.y);
    double count = 0, zsum = 0, psum = 0;
    for (size_t i = 0; i < h.size(); ++i) {
        if (KindOf(h.pos[i]) != int(ParticleKind::Fluid)) continue;
        const Vec4 x = h.pos[i];
        if (x.x < x0 || x.x > x0 + (box.hi.x - box.lo.x) || x.y < y0 ||
            x.y > y0 + (box.hi.y - box.lo.y) || x.z > zmin)
            continue;
        count += 1, zsum += x.z, psum += h.pressure[i];
    }
    const double weight = density * volume * g, buoy = 1000.0 * volume * g;
    std::printf(
        "cube %zu particles, bottom face %.3f d up; under it %.0f water particles (its "
        "footprint holds %.0f per layer) at mean z %.3f d, mean p %.0f Pa\n",
        b.size(), (zmin - 0.5 * d) / d, count, area / (d * d), zsum / std::max(count, 1.0) / d,
        psum / std::max(count, 1.0));
    std::printf(
        "water's force on it (last 0.25 s) %.2f N; weight %.2f N, rho0 g V %.2f N; "
        "(weight - water) / footprint %.0f Pa; particles touching the floor %d\n",
        fz / n, weight, buoy, (weight - fz / n) / area, world.lastContact(0).touching);
    return 0;
}
