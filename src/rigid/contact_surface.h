// Ground the bodies rest on: a floor plane or a heightfield terrain, as height and normal.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace strata {

/// What a body particle (a cube of side 2 `half`) at x touches: how deep it is in, and the unit
/// normal the ground pushes it along.
struct GroundContact {
    double penetration = 0.0;  ///< > 0 while it touches (m)
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// A surface z = h(x, y) with rock below it.
class ContactSurface {
  public:
    virtual ~ContactSurface() = default;
    virtual double Height(double x, double y) const = 0;
    /// Upward unit normal (-dh/dx, -dh/dy, 1) / |...|.
    virtual Eigen::Vector3d Normal(double x, double y) const = 0;
    /// The particle's face half below its centre against the surface's tangent plane: at height
    /// phi = (z - h(x, y)) n_z above it, penetration half - phi along n.
    virtual GroundContact Touch(const Eigen::Vector3d& x, double half) const {
        const Eigen::Vector3d n = Normal(x.x(), x.y());
        return {half - (x.z() - Height(x.x(), x.y())) * n.z(), n};
    }
};

/// The horizontal plane z = height.
class FloorPlane final : public ContactSurface {
  public:
    explicit FloorPlane(double height) : height_(height) {}
    double Height(double, double) const override { return height_; }
    Eigen::Vector3d Normal(double, double) const override { return Eigen::Vector3d::UnitZ(); }

  private:
    double height_;
};

/// Heights on a regular grid (x fastest: heights[j * nx + i] at (x0 + i dx, y0 + j dy)),
/// bilinear between the nodes, clamped to the edge beyond them; the normal is that of the
/// bilinear patch. Throws strata::Error for fewer than 2 x 2 nodes or a size mismatch.
class HeightfieldSurface final : public ContactSurface {
  public:
    HeightfieldSurface(int nx, int ny, double x0, double y0, double dx, double dy,
                       std::vector<double> heights);
    double Height(double x, double y) const override;
    Eigen::Vector3d Normal(double x, double y) const override;

  private:
    /// Cell (i, j) holding (x, y) clamped to the nodes, the fractions (tx, ty) in it, and
    /// whether x and y lie within the nodes.
    void Locate(double x, double y, int& i, int& j, double& tx, double& ty, bool& insideX,
                bool& insideY) const;
    double At(int i, int j) const { return heights_[size_t(j) * size_t(nx_) + size_t(i)]; }

    int nx_, ny_;
    double x0_, y0_, dx_, dy_;
    std::vector<double> heights_;
};

}  // namespace strata
