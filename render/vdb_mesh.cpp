// OpenVDB level set -> mesh through openvdb::tools::volumeToMesh, and .vdb grid reading.
#include "render/vdb_mesh.h"

#include <openvdb/tools/VolumeToMesh.h>

#include <vector>

#include "src/common/error.h"

namespace strata::render {

Mesh MeshFromLevelSet(openvdb::FloatGrid::ConstPtr grid, double isovalue, double adaptivity) {
    if (!grid) throw Error("render", "no level-set grid to mesh");
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(*grid, points, triangles, quads, isovalue, adaptivity);
    Mesh mesh;
    mesh.positions.reserve(points.size());
    for (const auto& p : points) mesh.positions.push_back({p.x(), p.y(), p.z()});
    mesh.triangles.reserve(triangles.size() + 2 * quads.size());
    for (const auto& t : triangles) mesh.triangles.push_back({t[0], t[1], t[2]});
    for (const auto& q : quads) {
        mesh.triangles.push_back({q[0], q[1], q[2]});
        mesh.triangles.push_back({q[0], q[2], q[3]});
    }
    if (SignedVolume(mesh) < 0.0) {
        for (auto& tri : mesh.triangles) std::swap(tri[1], tri[2]);
    }
    ComputeVertexNormals(mesh);
    return mesh;
}

openvdb::FloatGrid::ConstPtr ReadLevelSet(const std::string& path, const std::string& gridName) {
    openvdb::initialize();
    try {
        openvdb::io::File file(path);
        file.open();
        if (!file.hasGrid(gridName)) {
            std::string names;
            for (auto it = file.beginName(); it != file.endName(); ++it) {
                names += (names.empty() ? "" : ", ") + it.gridName();
            }
            file.close();
            throw Error(path, "no grid named \"" + gridName +
                                  "\" (grids: " + (names.empty() ? "none" : names) + ")");
        }
        openvdb::GridBase::Ptr base = file.readGrid(gridName);
        file.close();
        openvdb::FloatGrid::Ptr grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
        if (!grid) throw Error(path, "grid \"" + gridName + "\" is not a float grid");
        return grid;
    } catch (const openvdb::Exception& e) {
        throw Error(path, std::string("cannot read VDB: ") + e.what());
    }
}

Mesh MeshFromVdbFile(const std::string& path, const std::string& gridName) {
    return MeshFromLevelSet(ReadLevelSet(path, gridName));
}

}  // namespace strata::render
