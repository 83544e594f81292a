// Narrow-band level sets of the solid (from its occupancy grid) and of fluid particles, and the
// atomic .vdb writer.
#include "src/export/vdb_solid.h"

#include <openvdb/io/File.h>
#include <openvdb/tools/TopologyToLevelSet.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <optional>
#include <string_view>

#include "src/common/atomic_file.h"
#include "src/common/checksum.h"
#include "src/common/error.h"

namespace strata {
namespace {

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

/// Level-set voxels per solid voxel of `spacing` along each axis: spacing / opts.voxel rounded,
/// 2 for opts.voxel = 0.
int SubVoxels(double spacing, const VdbExportOptions& opts, const std::string& where) {
    if (!(opts.voxel >= 0) || !(opts.halfBandVoxels > 0)) {
        throw Error(where, "voxel must be >= 0 and halfBandVoxels > 0");
    }
    const int sub = opts.voxel == 0 ? 2 : static_cast<int>(std::lround(spacing / opts.voxel));
    if (sub < 1 || sub > 8) {
        throw Error(where, "voxel must lie between spacing / 8 and spacing (got " +
                               std::to_string(opts.voxel) + " m for spacing " +
                               std::to_string(spacing) + " m)");
    }
    return sub;
}

int HalfWidth(const VdbExportOptions& opts) {
    return std::max(1, static_cast<int>(std::ceil(opts.halfBandVoxels)));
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

/// The first rock voxel of `g` in storage order (x fastest), none in a grid without rock.
std::optional<openvdb::Coord> FirstRock(const OccupancyGrid& g) {
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i)
                if (g.solid[g.Index(i, j, k)]) return openvdb::Coord(i, j, k);
    return std::nullopt;
}

/// Level-set index (0,0,0) is the lowest of the sub^3 level-set voxels of the first rock voxel.
/// Its centre is placed from that rock voxel's centre rounded to float: the solid reached the
/// writer as float particle positions until it was handed on as its grid, and the same placement
/// keeps the files bit for bit those of earlier strata (the rounding moves it by < 1e-5 m).
openvdb::math::Transform::Ptr LevelSetTransform(const OccupancyGrid& g, const openvdb::Coord& first,
                                                int sub) {
    const double voxel = g.voxel / sub;
    const openvdb::Vec3d centre(float(g.originX + (first.x() + 0.5) * g.voxel),
                                float(g.originY + (first.y() + 0.5) * g.voxel),
                                float(g.originZ + (first.z() + 0.5) * g.voxel));
    openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(voxel);
    xform->postTranslate(centre - openvdb::Vec3d(0.5 * g.voxel - 0.5 * voxel));
    return xform;
}

}  // namespace

// The solid is voxelised rather than splatted: every rock voxel is split into sub^3 level-set
// voxels, and topologyToLevelSet puts the zero crossing on the boundary of that voxel set. The
// surface is thus exactly half a voxel outside the outermost rock voxel centres, watertight, and
// no narrow passage is closed (closingSteps = 0), unlike sphere splatting, whose surface bulges
// and dips between particles and whose radius must be tuned against the voxel size.
openvdb::FloatGrid::Ptr SolidLevelSet(const OccupancyGrid& g, const VdbExportOptions& opts,
                                      const std::string& where) {
    if (!(g.voxel > 0) || !std::isfinite(g.voxel)) throw Error(where, "spacing must be > 0");
    const std::optional<openvdb::Coord> first = FirstRock(g);
    if (!first) throw Error(where, "no solid rock to export");
    const int sub = SubVoxels(g.voxel, opts, where);
    InitializeOpenVdb();

    openvdb::BoolGrid::Ptr mask = openvdb::BoolGrid::create(false);
    mask->setTransform(LevelSetTransform(g, *first, sub));
    auto acc = mask->getAccessor();
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                if (!g.solid[g.Index(i, j, k)]) continue;
                const openvdb::Coord base((i - first->x()) * sub, (j - first->y()) * sub,
                                          (k - first->z()) * sub);
                for (int dz = 0; dz < sub; ++dz)
                    for (int dy = 0; dy < sub; ++dy)
                        for (int dx = 0; dx < sub; ++dx)
                            acc.setValueOn(base.offsetBy(dx, dy, dz), true);
            }
    openvdb::FloatGrid::Ptr solid = openvdb::tools::topologyToLevelSet(
        *mask, HalfWidth(opts), /*closingSteps=*/0, /*dilation=*/0, /*smoothingSteps=*/0);
    solid->setName("solid");
    solid->setGridClass(openvdb::GRID_LEVEL_SET);
    AddMetadata(*solid, "strata solid rock: signed distance in metres, negative inside", g.voxel,
                opts);
    return solid;
}

void WriteVdb(const std::string& path, const openvdb::GridCPtrVec& grids) {
    InitializeOpenVdb();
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
