// Bilinear heightfield surface.
#include "src/rigid/contact_surface.h"

#include <algorithm>
#include <cmath>

#include "src/common/error.h"

namespace strata {

HeightfieldSurface::HeightfieldSurface(int nx, int ny, double x0, double y0, double dx, double dy,
                                       std::vector<double> heights)
    : nx_(nx), ny_(ny), x0_(x0), y0_(y0), dx_(dx), dy_(dy), heights_(std::move(heights)) {
    if (nx < 2 || ny < 2 || !(dx > 0.0) || !(dy > 0.0))
        throw Error("contact surface", "a heightfield needs 2 x 2 nodes and positive spacings");
    if (heights_.size() != size_t(nx) * size_t(ny))
        throw Error("contact surface", "heightfield size does not match its nodes");
}

void HeightfieldSurface::Locate(double x, double y, int& i, int& j, double& tx, double& ty,
                                bool& insideX, bool& insideY) const {
    const double gx = (x - x0_) / dx_, gy = (y - y0_) / dy_;
    insideX = gx >= 0.0 && gx <= double(nx_ - 1);
    insideY = gy >= 0.0 && gy <= double(ny_ - 1);
    const double fx = std::clamp(gx, 0.0, double(nx_ - 1));
    const double fy = std::clamp(gy, 0.0, double(ny_ - 1));
    i = std::min(int(fx), nx_ - 2);
    j = std::min(int(fy), ny_ - 2);
    tx = fx - i;
    ty = fy - j;
}

double HeightfieldSurface::Height(double x, double y) const {
    int i, j;
    double tx, ty;
    bool inX, inY;
    Locate(x, y, i, j, tx, ty, inX, inY);
    return (At(i, j) * (1 - tx) + At(i + 1, j) * tx) * (1 - ty) +
           (At(i, j + 1) * (1 - tx) + At(i + 1, j + 1) * tx) * ty;
}

Eigen::Vector3d HeightfieldSurface::Normal(double x, double y) const {
    int i, j;
    double tx, ty;
    bool inX, inY;
    Locate(x, y, i, j, tx, ty, inX, inY);
    // Beyond the nodes the height is the edge's, constant along the axis that left the grid.
    const double hx =
        inX ? ((At(i + 1, j) - At(i, j)) * (1 - ty) + (At(i + 1, j + 1) - At(i, j + 1)) * ty) / dx_
            : 0.0;
    const double hy =
        inY ? ((At(i, j + 1) - At(i, j)) * (1 - tx) + (At(i + 1, j + 1) - At(i + 1, j)) * tx) / dy_
            : 0.0;
    return Eigen::Vector3d(-hx, -hy, 1.0).normalized();
}

}  // namespace strata
