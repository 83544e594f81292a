// The run summary's line on detached rock.
#include "src/erode/detached_rock.h"

#include <sstream>

namespace strata {

DetachedRock DescribeDetachedRock(const RockComponents& rock, double soluteSpacing,
                                  const std::string& leftInPlace) {
    DetachedRock d;
    d.leftInPlace = leftInPlace;
    d.pieces = int(rock.bodies.size());
    for (const RockBody& b : rock.bodies) d.particles += b.particles;
    d.volume = double(d.particles) * soluteSpacing * soluteSpacing * soluteSpacing;
    return d;
}

std::string DetachedRock::Summary() const {
    if (pieces == 0) return "none";
    std::ostringstream s;
    s << pieces << " piece(s), " << volume << " m^3, cut loose from the terrain";
    if (!leftInPlace.empty()) s << " and left in place (" << leftInPlace << ")";
    return s.str();
}

}  // namespace strata
