// Scene drawing: vertex arrays, GL_LIGHT0 as the sun, 3-D colour textures via object-linear texgen.
#include "render/draw.h"

#include <GL/gl.h>

#include <algorithm>
#include <string>

#include "src/common/error.h"

namespace strata::render {
namespace {

void SetUpLighting(const Lighting& lighting, const ViewMatrices& view) {
    const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const GLfloat ambient[4] = {lighting.ambient, lighting.ambient, lighting.ambient, 1.0f};
    const GLfloat diffuse[4] = {lighting.diffuse, lighting.diffuse, lighting.diffuse, 1.0f};
    const auto sun = DirectionFromAngles(lighting.sunAzimuthDeg, lighting.sunElevationDeg);
    const GLfloat position[4] = {GLfloat(sun[0]), GLfloat(sun[1]), GLfloat(sun[2]), 0.0f};
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(view.view.data());
    glLightfv(GL_LIGHT0, GL_POSITION, position);  // transformed by the view: world direction
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);  // the vertical exaggeration scales normals
    glMultMatrixd(view.model.data());
}

// Uploads `volume` as the bound 3-D texture and generates texture coordinates from the
// object-space position, so each pixel looks up the colour at its own 3-D point.
GLuint BindColorVolume(const ColorVolume& volume) {
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_3D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB8, volume.nx, volume.ny, volume.nz, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, volume.rgb.data());
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    const GLenum coords[3] = {GL_S, GL_T, GL_R};
    const GLenum gens[3] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R};
    const Vec3 e = volume.bounds.Extent();
    for (int i = 0; i < 3; ++i) {
        GLdouble plane[4] = {0.0, 0.0, 0.0, -double(volume.bounds.min[i]) / e[i]};
        plane[i] = 1.0 / e[i];
        glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGendv(coords[i], GL_OBJECT_PLANE, plane);
        glEnable(gens[i]);
    }
    glEnable(GL_TEXTURE_3D);
    return texture;
}

void UnbindColorVolume(GLuint texture) {
    glDisable(GL_TEXTURE_3D);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDeleteTextures(1, &texture);
}

void DrawItemMesh(const DrawItem& item) {
    const Mesh& mesh = *item.mesh;
    if (mesh.Empty()) return;
    GLuint texture = 0;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    // Stride 0: OpenGL reads tightly packed float triples.
    static_assert(sizeof(Vec3) == 3 * sizeof(float), "Vec3 must be three packed floats");
    glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
    if (item.volume != nullptr) {
        glColor3f(1.0f, 1.0f, 1.0f);
        texture = BindColorVolume(*item.volume);
    } else if (mesh.colors.size() == mesh.positions.size()) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(3, GL_FLOAT, 0, mesh.colors.data());
    } else {
        glColor3f(item.flatColor[0], item.flatColor[1], item.flatColor[2]);
    }
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.triangles.size() * 3), GL_UNSIGNED_INT,
                   mesh.triangles.data());
    if (texture != 0) UnbindColorVolume(texture);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

// A translucent tank over the scene's x-y footprint: the surface at the water level and four
// side walls down to the bottom of the scene, a hair outside the terrain skirts so the
// submerged part of a skirt shows through blue. Unlit, blended, depth-tested but not
// depth-writing, after all opaque geometry.
void DrawWater(const Water& water, const Bounds& bounds) {
    const Vec3 e = bounds.Extent();
    const float pad = 1e-3f * std::max({e[0], e[1], e[2], 1.0f});
    const float x0 = bounds.min[0] - pad, x1 = bounds.max[0] + pad;
    const float y0 = bounds.min[1] - pad, y1 = bounds.max[1] + pad;
    const float top = float(water.level), bottom = std::min(top, bounds.min[2] - pad);
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);  // keep the picture opaque
    glColor4f(water.color[0], water.color[1], water.color[2], water.opacity);
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, top);
    glVertex3f(x1, y0, top);
    glVertex3f(x1, y1, top);
    glVertex3f(x0, y1, top);
    if (water.sides && bottom < top) {
        const float corners[5][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
        for (int k = 0; k < 4; ++k) {
            glVertex3f(corners[k][0], corners[k][1], bottom);
            glVertex3f(corners[k + 1][0], corners[k + 1][1], bottom);
            glVertex3f(corners[k + 1][0], corners[k + 1][1], top);
            glVertex3f(corners[k][0], corners[k][1], top);
        }
    }
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

}  // namespace

void DrawScene(const std::vector<DrawItem>& items, const ViewMatrices& view,
               const SceneStyle& style, const Bounds& sceneBounds) {
    glClearColor(style.background[0], style.background[1], style.background[2], 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);  // dithering would make output depend on pixel position noise
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(view.projection.data());
    SetUpLighting(style.lighting, view);
    for (const DrawItem& item : items) {
        if (item.mesh != nullptr) DrawItemMesh(item);
    }
    if (style.water && !sceneBounds.Empty()) DrawWater(*style.water, sceneBounds);
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) throw Error("render", "OpenGL error " + std::to_string(error));
}

}  // namespace strata::render
