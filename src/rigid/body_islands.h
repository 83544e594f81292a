// BodyIslands: which rigid bodies may touch within a step, found on a grid of their bounding
// spheres (O(bodies) for scattered pieces, where every pair was tested before).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace strata {

/// One body as the grouping sees it: the centre and radius of a sphere it cannot leave within
/// the step. A negative reach leaves the body out (retired).
struct BodySphere {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double reach = 0.0;
};

/// The connected groups of the graph joining two bodies whose spheres overlap (centres closer
/// than the sum of their reaches). Each group lists its bodies in index order and the groups
/// come in the order of their first body, so the result depends on the bodies alone, not on the
/// order pairs are found in. A body alone is a group of one.
std::vector<std::vector<size_t>> BodyIslands(const std::vector<BodySphere>& bodies);

}  // namespace strata
