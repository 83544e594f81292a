// Headless GL: OSMesa renders without a display, produces pixels, and its depth buffer works.
#include <gtest/gtest.h>

#include "render/draw.h"
#include "render/osmesa_context.h"
#include "render/views.h"
#include "src/common/error.h"
#include "tests/render/test_scenes.h"

namespace strata::render {
namespace {

Mesh Square(float x0, float y0, float x1, float y1, float z, Color3 color) {
    Mesh mesh;
    mesh.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
    mesh.normals.assign(4, {0.0f, 0.0f, 1.0f});
    mesh.colors.assign(4, color);
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    return mesh;
}

Rgba8 At(const Image& image, int x, int y) {
    const uint8_t* p = image.Pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
}

TEST(RenderHeadless, ProducesANonEmptyImage) {
    RenderOptions options;
    options.width = 96;
    options.height = 64;
    const Image image = RenderHeightfield(testing::MesaTerrain(), options);
    ASSERT_EQ(image.width, 96);
    ASSERT_EQ(image.height, 64);
    const Rgba8 background = ToRgba8(options.background);
    int terrain = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) terrain += At(image, x, y) != background;
    }
    EXPECT_GT(terrain, image.width * image.height / 5);
}

// A near red square over the middle of a far green one: red must win whichever is drawn
// first, which only holds if the depth buffer works.
TEST(RenderHeadless, NearObjectOccludesFarObject) {
    const Mesh farSquare = Square(0.0f, 0.0f, 10.0f, 10.0f, 0.0f, {0.0f, 1.0f, 0.0f});
    const Mesh nearSquare = Square(3.0f, 3.0f, 7.0f, 7.0f, 5.0f, {1.0f, 0.0f, 0.0f});
    Bounds bounds = farSquare.ComputeBounds();
    bounds.Extend(nearSquare.ComputeBounds());
    SceneStyle style;
    style.lighting = {0.0, 90.0, 0.0f, 1.0f};  // sun overhead: lit colour = base colour
    for (bool nearFirst : {true, false}) {
        OsmesaContext context(40, 40);
        const std::vector<DrawItem> items =
            nearFirst ? std::vector<DrawItem>{{&nearSquare}, {&farSquare}}
                      : std::vector<DrawItem>{{&farSquare}, {&nearSquare}};
        DrawScene(items, TopDownView(bounds, 1.0), style, bounds);
        const Image image = context.ReadImage();
        EXPECT_EQ(At(image, 20, 20), (Rgba8{255, 0, 0, 255})) << "near first: " << nearFirst;
        EXPECT_EQ(At(image, 4, 4), (Rgba8{0, 255, 0, 255})) << "near first: " << nearFirst;
    }
}

TEST(RenderHeadless, TopRowOfImageIsNorth) {
    const Mesh south = Square(0.0f, 0.0f, 10.0f, 5.0f, 0.0f, {0.0f, 0.0f, 1.0f});
    const Mesh north = Square(0.0f, 5.0f, 10.0f, 10.0f, 0.0f, {1.0f, 1.0f, 0.0f});
    Bounds bounds = south.ComputeBounds();
    bounds.Extend(north.ComputeBounds());
    SceneStyle style;
    style.lighting = {0.0, 90.0, 0.0f, 1.0f};
    OsmesaContext context(20, 20);
    DrawScene({{&south}, {&north}}, TopDownView(bounds, 1.0), style, bounds);
    const Image image = context.ReadImage();
    EXPECT_EQ(At(image, 10, 2), (Rgba8{255, 255, 0, 255}));
    EXPECT_EQ(At(image, 10, 17), (Rgba8{0, 0, 255, 255}));
}

TEST(RenderHeadless, SameInputGivesIdenticalPixels) {
    RenderOptions options;
    options.width = 120;
    options.height = 90;
    const Heightfield terrain = testing::MesaTerrain();
    const Image a = RenderHeightfield(terrain, options, testing::StrataColors());
    const Image b = RenderHeightfield(terrain, options, testing::StrataColors());
    EXPECT_TRUE(a == b);
}

TEST(RenderHeadless, BadSizeIsAnError) {
    EXPECT_THROW(OsmesaContext(0, 10), Error);
    RenderOptions options;
    options.width = -3;
    EXPECT_THROW(RenderHeightfield(testing::MesaTerrain(), options), Error);
}

}  // namespace
}  // namespace strata::render
