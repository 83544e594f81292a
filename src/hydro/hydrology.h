// Hydrology of a heightfield (issue 15, "water where the terrain has it"): where still water
// stands, how water runs off, and where the rivers are. Host code, no GDAL: the core-only build
// has it. Typical use:
//
//   const auto sea = hydro::SeaMask(hf, waterLevel);            // still_water.h
//   const auto flow = hydro::RouteFlow(hf, &sea);               // flow_routing.h
//   const auto rivers = hydro::ChannelNetwork(flow, 1e6, &sea); // river_network.h
//   const auto main = hydro::MainRiver(flow, rivers);
//
// Cells are row-major indices (row * width + col) of the heightfield, as uint32_t.
#pragma once

#include "src/hydro/d8.h"
#include "src/hydro/flow_routing.h"
#include "src/hydro/priority_flood.h"
#include "src/hydro/river_network.h"
#include "src/hydro/still_water.h"
