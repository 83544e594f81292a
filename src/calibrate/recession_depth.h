// How deep a face must recede, receding at one speed everywhere, to dissolve a fraction of a rock:
// the geometry in an area law. A face receding at speed w loses volume at w S(t); early on S(t)
// is still S and the depth to a fraction f is f V / S (Eq. 6's T ~ 1 / S), but by 95 % S(t) has
// shrunk by an amount that depends on the shape (a thin plate's faces meet at half its
// thickness, a sphere's at its centre), so T95 follows this depth, not 1 / S.
#pragma once

#include <vector>

#include "cuda/platform.h"
#include "src/calibrate/stirred_tank.h"

namespace strata {

/// The dissolved fraction of a rock against the depth its faces have receded, the rock given as
/// particles on a cubic lattice: the rock as simulated, not the shape it samples (at L/d = 8 a
/// plate 0.34 L thick is three layers, 0.375 L). A particle's cell is crossed by the face from
/// when it has receded to one spacing short of the particle's distance from the nearest lattice
/// site outside the rock until it reaches that distance. On faces along the lattice that is
/// exact at whole spacings; on a face at a slant the first shells hold fewer sites per area and
/// go deeper than they should (a lattice sphere's depth to 5 % is 25 % more than f V / S at 32
/// across), which matters early and not by 95 %, where the depth is set by the thickness.
class RecessionCurve {
  public:
    /// Rock particles at lattice sites of spacing d (any origin).
    RecessionCurve(const std::vector<Vec3>& sites, float spacing);
    /// The unit-volume shape (units of L) sampled at `resolution` sites across L.
    static RecessionCurve OfShape(RockShape shape, int resolution);

    /// Dissolved fraction once every face has receded by `depth` (the unit of the spacing).
    double FractionAt(double depth) const;
    /// The depth at which the dissolved fraction reaches f in (0, 1).
    double DepthAt(double f) const;

  private:
    std::vector<double> distance_;  ///< per particle, to the nearest site outside the rock
    double spacing_;
};

}  // namespace strata
