// Fixed inputs of the render tests, all generated deterministically (no GDAL).
#include "tests/render/test_scenes.h"

#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace strata::render::testing {
namespace {

double SmoothStep(double u) {  // 0 below -1, 1 above 1
    const double t = std::clamp(0.5 * (u + 1.0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

double MesaHeight(double x, double y, double retreat) {
    double z = 20.0 + 6.0 * std::sin(x / 130.0) * std::cos(y / 170.0);
    // Mesa: a wobbly outline, bench cliff at d = 0, upper cliff 60 m further in.
    const double dx = x - 360.0, dy = y - 370.0;
    const double theta = std::atan2(dy, dx);
    const double radius = 200.0 + 25.0 * std::sin(3.0 * theta) + 15.0 * std::cos(5.0 * theta);
    const double d = std::hypot(dx, dy) - (radius - retreat);
    constexpr double kCliff = 10.0;  // half-width of a cliff face in metres
    z += 55.0 * SmoothStep(-d / kCliff) + 50.0 * SmoothStep((-70.0 - d) / kCliff);
    if (d > 0.0 && d < 80.0) z += 14.0 * (1.0 - d / 80.0) * (1.0 - d / 80.0);  // talus apron
    // Terraced ridge along the segment (640, 80) - (900, 640).
    const double ax = 640.0, ay = 80.0, bx = 900.0, by = 640.0;
    const double t = std::clamp(((x - ax) * (bx - ax) + (y - ay) * (by - ay)) /
                                    ((bx - ax) * (bx - ax) + (by - ay) * (by - ay)),
                                0.0, 1.0);
    const double s = std::hypot(x - (ax + t * (bx - ax)), y - (ay + t * (by - ay)));
    const double v = 4.0 * std::exp(-(s / (90.0 - 0.3 * retreat)) * (s / (90.0 - 0.3 * retreat)));
    const double step = std::floor(v);
    z += 18.0 * (step + SmoothStep((v - step - 0.85) / 0.15));
    if (retreat > 0.0) {  // a gully cut into the mesa from the east
        const double q = y - (370.0 + 0.35 * (x - 360.0));
        const double along = SmoothStep((x - 380.0) / 40.0);
        z -= along * std::min(z - 20.0, 45.0) * std::exp(-(q / 22.0) * (q / 22.0));
    }
    return z;
}

}  // namespace

Heightfield MesaTerrain(double retreat) {
    Heightfield hf;
    hf.width = 96;
    hf.height = 72;
    hf.cellSizeX = hf.cellSizeY = 10.0;
    hf.z.resize(hf.CellCount());
    hf.valid.assign(hf.CellCount(), 1);
    for (int row = 0; row < hf.height; ++row) {
        for (int col = 0; col < hf.width; ++col) {
            hf.z[hf.Index(col, row)] = float(
                MesaHeight(col * hf.cellSizeX, (hf.height - 1 - row) * hf.cellSizeY, retreat));
        }
    }
    return hf;
}

ColorFn StrataColors(double thickness) {
    return [thickness](double x, double y, double z) -> Color3 {
        static constexpr Color3 kLayers[6] = {{0.80f, 0.52f, 0.36f}, {0.92f, 0.80f, 0.62f},
                                              {0.58f, 0.33f, 0.24f}, {0.87f, 0.67f, 0.47f},
                                              {0.68f, 0.62f, 0.56f}, {0.52f, 0.28f, 0.20f}};
        const double dipped = z + 0.02 * x - 0.01 * y;
        const long layer = long(std::floor(dipped / thickness));
        return kLayers[((layer % 6) + 6) % 6];
    };
}

Heightfield KagweneTerrain() {
    const std::string path = std::string(STRATA_RENDER_DATA_DIR) + "/kagwene_64.r32";
    Heightfield hf;
    hf.width = hf.height = 64;
    hf.cellSizeX = hf.cellSizeY = 30.70955;
    hf.z.resize(hf.CellCount());
    hf.valid.resize(hf.CellCount());
    hf.sourcePath = path;
    FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) throw std::runtime_error("cannot open " + path);
    const size_t read = std::fread(hf.z.data(), sizeof(float), hf.z.size(), file);
    std::fclose(file);
    if (read != hf.z.size()) throw std::runtime_error("short read of " + path);
    for (size_t i = 0; i < hf.z.size(); ++i) hf.valid[i] = hf.z[i] > -9000.0f ? 1 : 0;
    return hf;
}

Heightfield ArchGround() {
    Heightfield hf;
    hf.width = 31;
    hf.height = 21;
    hf.cellSizeX = hf.cellSizeY = 4.0;
    hf.z.assign(hf.CellCount(), 1.0f);
    hf.valid.assign(hf.CellCount(), 1);
    return hf;
}

openvdb::FloatGrid::Ptr ArchLevelSet() {
    openvdb::initialize();
    constexpr float kVoxel = 0.5f;
    const auto transform = openvdb::math::Transform::createLinearTransform(kVoxel);
    auto box = openvdb::tools::createLevelSetBox<openvdb::FloatGrid>(
        openvdb::BBoxd({30.0, 32.0, 0.0}, {90.0, 48.0, 36.0}), *transform);
    auto hole = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        24.0f, openvdb::Vec3f(60.0f, 40.0f, 0.0f), kVoxel);
    openvdb::tools::csgDifference(*box, *hole);
    box->setName("solid");
    return box;
}

}  // namespace strata::render::testing
