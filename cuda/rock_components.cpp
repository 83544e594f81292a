// Host side of the rock's components: the bodies of a labelling.
#include "rock_components.h"

#include <map>

namespace strata {

std::vector<RockBody> BodiesOf(const std::vector<uint32_t>& labelById) {
    std::map<uint32_t, int> count;
    for (uint32_t label : labelById)
        if (label < kTerrainLabel) ++count[label];
    std::vector<RockBody> bodies;
    bodies.reserve(count.size());
    for (const auto& [label, particles] : count) bodies.push_back({label, particles});
    return bodies;
}

}  // namespace strata
