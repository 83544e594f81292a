// The spellings of the particle core's configuration enums (host code only): the preset keys
// sim.solver and sim.dissolution_model, the CLI's --solver, and the names reports print.
#pragma once

#include "../src/common/choice.h"
#include "dissolution_params.h"
#include "sph_params.h"

namespace strata {

inline constexpr Choice<PressureSolver> kPressureSolvers[] = {{"wcsph", PressureSolver::Wcsph},
                                                              {"dfsph", PressureSolver::Dfsph}};
inline constexpr Choice<DissolutionModel> kDissolutionModels[] = {
    {"surface", DissolutionModel::Surface}, {"paper", DissolutionModel::Paper}};

}  // namespace strata
