// Narrow-band level sets of the solid and fluid particles, written atomically to a .vdb file.
#include "src/export/vdb_solid.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/TopologyToLevelSet.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <string_view>

#include "src/common/atomic_file.h"
#include "src/common/checksum.h"
#include "src/common/error.h"

namespace strata {
namespace {

using Points = std::vector<std::array<float, 3>>;

// Fluid particles as OpenVDB's ParticlesToLevelSet reads them.
struct ParticleList {
    using PosType = openvdb::Vec3R;
    const Points& points;
    size_t size() const { return points.size(); }
    void getPos(size_t n, openvdb::Vec3R& xyz) const {
        xyz = openvdb::Vec3R(points[n][0], points[n][1], points[n][2]);
    }
};

/// OpenVDB writes a random UUID into every file's header (io::Archive::writeHeader: after the
/// 8-byte magic, the file and library versions and the grid-offsets flag, 36 characters), so
/// two writes of the same grids differed in 36 bytes and no run's outputs could be compared
/// bit for bit (a resumed run with the uninterrupted one, issue 18). The UUID is replaced by one
/// made from a hash of everything after it, in the RFC 9562 version-8 (custom) layout: files
/// still tell apart as their grids do, and the same grids give the same file.
void UseContentUuid(const std::string& path) {
    constexpr size_t kAt = 8 + 4 + 4 + 4 + 1, kLength = 36;
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const std::string_view uuid = std::string_view(bytes).substr(std::min(kAt, bytes.size()));
    const bool layout = uuid.size() > kLength && uuid[8] == '-' && uuid[13] == '-' &&
                        uuid[18] == '-' && uuid[23] == '-';
    if (!layout) throw Error(path, "OpenVDB wrote a header of an unknown layout (no UUID at 21)");
    const std::string_view rest = uuid.substr(kLength);
    const uint64_t a = Fnv1a64(rest.data(), rest.size());
    const uint64_t b = Fnv1a64(rest.data(), rest.size(), a);
    const uint64_t hi = (a & ~0xF000ull) | 0x8000ull;                         // version 8
    const uint64_t lo = (b & 0x3FFFFFFFFFFFFFFFull) | 0x8000000000000000ull;  // variant 10
    char text[kLength + 1];
    std::snprintf(text, sizeof text, "%08llx-%04llx-%04llx-%04llx-%012llx",
                  static_cast<unsigned long long>(hi >> 32),
                  static_cast<unsigned long long>((hi >> 16) & 0xFFFF),
                  static_cast<unsigned long long>(hi & 0xFFFF),
                  static_cast<unsigned long long>(lo >> 48),
                  static_cast<unsigned long long>(lo & 0xFFFFFFFFFFFFull));
    f.clear();
    f.seekp(std::streamoff(kAt));
    f.write(text, std::streamsize(kLength));
    f.close();
    if (!f) throw Error(path, "cannot write the OpenVDB header's UUID");
}

void InitializeOpenVdb() {
    static std::once_flag once;
    std::call_once(once, [] { openvdb::initialize(); });
}

void AddMetadata(openvdb::GridBase& grid, const std::string& description, double spacing,
                 const VdbExportOptions& opts) {
    grid.insertMeta("units", openvdb::StringMetadata("m"));
    grid.insertMeta("description", openvdb::StringMetadata(description));
    grid.insertMeta("particle_spacing", openvdb::DoubleMetadata(spacing));
    for (const auto& [key, value] : opts.metadata) {
        grid.removeMeta(key);
        grid.insertMeta(key, openvdb::StringMetadata(value));
    }
}

// The solid is voxelised rather than splatted: every lattice particle owns the cube of side
// `spacing` around it, split into sub^3 level-set voxels, and topologyToLevelSet puts the zero
// crossing on the boundary of that voxel set. The surface is thus exactly half a spacing outside
// the outermost particle centres, watertight for any lattice, and no narrow passage is closed
// (closingSteps = 0), unlike sphere splatting, whose surface bulges and dips between particles
// and whose radius must be tuned against the voxel size.
openvdb::FloatGrid::Ptr SolidLevelSet(const Points& points, double spacing, int sub, int halfWidth,
                                      const openvdb::math::Transform& xform) {
    openvdb::BoolGrid::Ptr mask = openvdb::BoolGrid::create(false);
    mask->setTransform(xform.copy());
    auto acc = mask->getAccessor();
    const std::array<float, 3>& anchor = points.front();
    for (const auto& p : points) {
        openvdb::Coord base;
        for (int a = 0; a < 3; ++a) {
            base[a] = static_cast<openvdb::Int32>(std::lround((p[a] - anchor[a]) / spacing)) * sub;
        }
        for (int dz = 0; dz < sub; ++dz)
            for (int dy = 0; dy < sub; ++dy)
                for (int dx = 0; dx < sub; ++dx) acc.setValueOn(base.offsetBy(dx, dy, dz), true);
    }
    return openvdb::tools::topologyToLevelSet(*mask, halfWidth, /*closingSteps=*/0,
                                              /*dilation=*/0, /*smoothingSteps=*/0);
}

// Fluid particles move freely, so they are splatted as overlapping spheres (radius 0.75 spacing,
// at least the 1.5 voxels OpenVDB needs to rasterise a particle).
openvdb::FloatGrid::Ptr FluidLevelSet(const Points& points, double spacing, double voxel,
                                      int halfWidth, const openvdb::math::Transform& xform) {
    openvdb::FloatGrid::Ptr grid =
        openvdb::FloatGrid::create(static_cast<float>(voxel * halfWidth));
    grid->setTransform(xform.copy());
    grid->setGridClass(openvdb::GRID_LEVEL_SET);
    const double radius = std::max(0.75 * spacing, 1.5 * voxel);
    openvdb::tools::particlesToSdf(ParticleList{points}, *grid, radius);
    return grid;
}

bool Finite(const Points& points) {
    return std::all_of(points.begin(), points.end(), [](const std::array<float, 3>& p) {
        return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    });
}

}  // namespace

void WriteSolidVdb(const std::string& path, const Points& solidPoints, double spacing,
                   const Points* fluidPoints, const VdbExportOptions& opts) {
    if (!(spacing > 0) || !std::isfinite(spacing)) throw Error(path, "spacing must be > 0");
    if (solidPoints.empty()) throw Error(path, "no solid particles to export");
    if (!Finite(solidPoints) || (fluidPoints && !Finite(*fluidPoints))) {
        throw Error(path, "particle positions must be finite");
    }
    if (!(opts.voxel >= 0) || !(opts.halfBandVoxels > 0)) {
        throw Error(path, "voxel must be >= 0 and halfBandVoxels > 0");
    }
    const int sub = opts.voxel == 0 ? 2 : static_cast<int>(std::lround(spacing / opts.voxel));
    if (sub < 1 || sub > 8) {
        throw Error(path, "voxel must lie between spacing / 8 and spacing (got " +
                              std::to_string(opts.voxel) + " m for spacing " +
                              std::to_string(spacing) + " m)");
    }
    const double voxel = spacing / sub;
    const int halfWidth = std::max(1, static_cast<int>(std::ceil(opts.halfBandVoxels)));
    InitializeOpenVdb();

    // Index (0,0,0) is the lowest sub-voxel of the first particle's cube.
    openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(voxel);
    const std::array<float, 3>& anchor = solidPoints.front();
    xform->postTranslate(openvdb::Vec3d(anchor[0], anchor[1], anchor[2]) -
                         openvdb::Vec3d(0.5 * spacing - 0.5 * voxel));

    openvdb::GridPtrVec grids;
    openvdb::FloatGrid::Ptr solid = SolidLevelSet(solidPoints, spacing, sub, halfWidth, *xform);
    solid->setName("solid");
    solid->setGridClass(openvdb::GRID_LEVEL_SET);
    AddMetadata(*solid, "strata solid rock: signed distance in metres, negative inside", spacing,
                opts);
    grids.push_back(solid);
    if (fluidPoints && !fluidPoints->empty()) {
        openvdb::FloatGrid::Ptr fluid =
            FluidLevelSet(*fluidPoints, spacing, voxel, halfWidth, *xform);
        fluid->setName("fluid");
        AddMetadata(*fluid, "strata fluid: signed distance in metres, negative inside", spacing,
                    opts);
        grids.push_back(fluid);
    }

    AtomicOutput output(path);
    try {
        openvdb::io::File file(output.TempPath());
        file.write(grids);
        file.close();
        // io::File::write does not check its stream: a write that failed part-way (a full
        // disk, a file-size limit) left a truncated file that went on to replace the last good
        // one. Only a file that reads back whole is committed.
        try {
            openvdb::io::File check(output.TempPath());
            check.open(false);
            check.getGrids();
            check.close();
        } catch (const std::exception& e) {
            throw Error(path,
                        "the OpenVDB file written does not read back whole (a full disk "
                        "or a file-size limit?): " +
                            std::string(e.what()));
        }
        UseContentUuid(output.TempPath());
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(path, std::string("cannot write OpenVDB file: ") + e.what());
    }
    output.Commit();
}

}  // namespace strata
