// Meshes: heightfield triangulation around nodata, local coordinates, VDB solids and files.
#include <gtest/gtest.h>
#include <openvdb/openvdb.h>

#include <cmath>
#include <numbers>

#include "render/heightfield_mesh.h"
#include "render/vdb_mesh.h"
#include "src/common/error.h"
#include "tests/render/golden.h"
#include "tests/render/test_scenes.h"

namespace strata::render {
namespace {

Heightfield Grid3(float z = 5.0f) {
    Heightfield hf;
    hf.width = 3;
    hf.height = 3;
    hf.cellSizeX = 2.0;
    hf.cellSizeY = 3.0;
    hf.z.assign(9, z);
    hf.valid.assign(9, 1);
    return hf;
}

TEST(RenderMesh, HeightfieldUsesLocalCoordinates) {
    Heightfield hf = Grid3();
    hf.z[hf.Index(0, 0)] = 9.0f;
    std::vector<size_t> cells;
    const Mesh mesh = MeshFromHeightfield(hf, &cells);
    ASSERT_EQ(mesh.positions.size(), 9u);
    EXPECT_EQ(mesh.triangles.size(), 8u);
    EXPECT_EQ(cells[0], hf.Index(0, 0));
    // Row 0 is the north edge: y = (height - 1 - row) * cellSizeY.
    EXPECT_EQ(mesh.positions[0], (Vec3{0.0f, 6.0f, 9.0f}));
    EXPECT_EQ(mesh.positions[hf.Index(2, 2)], (Vec3{4.0f, 0.0f, 5.0f}));
}

TEST(RenderMesh, FlatHeightfieldFacesUp) {
    const Mesh mesh = MeshFromHeightfield(Grid3());
    for (const Vec3& n : mesh.normals) EXPECT_NEAR(n[2], 1.0, 1e-6);
}

TEST(RenderMesh, SkipsTrianglesTouchingInvalidCells) {
    Heightfield hf = Grid3();
    hf.valid[hf.Index(1, 1)] = 0;  // the centre touches all four squares
    EXPECT_EQ(MeshFromHeightfield(hf).triangles.size(), 4u);
    hf = Grid3();
    hf.valid[hf.Index(0, 0)] = 0;  // a corner touches one square
    const Mesh mesh = MeshFromHeightfield(hf);
    EXPECT_EQ(mesh.triangles.size(), 7u);
    EXPECT_EQ(mesh.positions.size(), 8u);
    hf.z[hf.Index(2, 2)] = NAN;  // non-finite heights count as invalid too
    EXPECT_EQ(MeshFromHeightfield(hf).triangles.size(), 6u);  // one per corner square
}

TEST(RenderMesh, SkirtWallsTheOutlineDownToTheBase) {
    Mesh mesh = MeshFromHeightfield(Grid3());
    AddSkirt(mesh, 1.0f);
    // The 2x2-square grid has 8 outline edges: 8 shared wall columns, 2 triangles per edge.
    EXPECT_EQ(mesh.positions.size(), 9u + 16u);
    EXPECT_EQ(mesh.triangles.size(), 8u + 16u);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (size_t v = 9; v < mesh.positions.size(); ++v) {
        const Vec3& p = mesh.positions[v];
        const Vec3& n = mesh.normals[v];
        EXPECT_EQ(n[2], 0.0f);
        if (p[0] == 0.0f && p[1] == 3.0f) {
            EXPECT_EQ(n, (Vec3{-1.0f, 0.0f, 0.0f}));  // middle of the west side
        }
        if (p[0] == 2.0f && p[1] == 0.0f) {
            EXPECT_EQ(n, (Vec3{0.0f, -1.0f, 0.0f}));  // middle of the south side
        }
        EXPECT_TRUE(p[2] == 5.0f || p[2] == 1.0f);
    }
    for (size_t t = 8; t < mesh.triangles.size(); ++t) {  // wall triangles face outward
        const auto& tri = mesh.triangles[t];
        const Vec3 &a = mesh.positions[tri[0]], &b = mesh.positions[tri[1]],
                   &c = mesh.positions[tri[2]];
        const float cx = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
        const float cy = (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]);
        const Vec3& n = mesh.normals[tri[0]];
        EXPECT_GT(cx * n[0] + cy * n[1], 0.0f) << "triangle " << t;
    }
}

TEST(RenderMesh, ArchLevelSetIsAClosedOutwardSolid) {
    const Mesh mesh = MeshFromLevelSet(testing::ArchLevelSet());
    ASSERT_FALSE(mesh.Empty());
    const Bounds b = mesh.ComputeBounds();
    EXPECT_NEAR(b.min[0], 30.0, 1.0);
    EXPECT_NEAR(b.max[0], 90.0, 1.0);
    EXPECT_NEAR(b.max[2], 36.0, 1.0);
    // Box minus the part of the r = 24 sphere inside it (|y| < 8, z > 0).
    const double box = 60.0 * 16.0 * 36.0;
    const double cut = std::numbers::pi / 2.0 * (24.0 * 24.0 * 16.0 - 2.0 * 512.0 / 3.0);
    EXPECT_NEAR(SignedVolume(mesh), box - cut, 0.03 * (box - cut));
}

TEST(RenderMesh, ReadsTheSolidGridFromAVdbFile) {
    const std::string path = testing::OutputPath("arch.vdb");
    openvdb::io::File(path).write({testing::ArchLevelSet()});
    EXPECT_FALSE(MeshFromVdbFile(path).Empty());
    try {
        ReadLevelSet(path, "density");
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), path);
        EXPECT_NE(std::string(e.what()).find("solid"), std::string::npos) << e.what();
    }
    EXPECT_THROW(ReadLevelSet(testing::OutputPath("absent.vdb")), Error);
}

}  // namespace
}  // namespace strata::render
