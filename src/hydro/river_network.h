// Rivers on a FlowField: the channel network of cells whose contributing area reaches a
// threshold (the constant-area channel initiation of O'Callaghan & Mark 1984), its sources
// (channel heads), the D8 path of each source to where it leaves the raster or enters a sink
// (the sea), and the main river.
#pragma once

#include <cstdint>
#include <vector>

#include "src/hydro/flow_routing.h"

namespace strata::hydro {

/// 1 where the contributing area (m^2) is >= minArea, else 0.
std::vector<uint8_t> ChannelMask(const FlowField& flow, double minArea);

/// Channel heads: channel cells (contributing area >= minArea) into which no channel cell
/// drains, in index order. The D8 paths from them cover the whole channel network, because
/// accumulation only grows downstream.
std::vector<uint32_t> ChannelHeads(const FlowField& flow, double minArea);

/// River sources from a raster mask of the flow field's size: valid cells with a value > 0,
/// in index order (e.g. springs painted by an artist). Throws strata::Error on a size mismatch.
std::vector<uint32_t> SourcesFromMask(const FlowField& flow, const std::vector<float>& mask);

/// The D8 path from `start` downstream, `start` first, ending at the first outlet or the first
/// cell with a nonzero `sinks` value (e.g. the sea mask), which is included.
std::vector<uint32_t> PathToOutlet(const FlowField& flow, uint32_t start,
                                   const std::vector<uint8_t>* sinks = nullptr);

/// One source's stretch of river: its cells from the source downstream until the river meets
/// a stretch traced before (a confluence), or until it ends. Every river cell is in exactly
/// one reach, so the network costs 4 bytes per river cell however many sources share a path.
struct RiverReach {
    uint32_t source = 0;          ///< where this reach starts
    std::vector<uint32_t> cells;  ///< downstream order; empty if the source lies on an
                                  ///< earlier reach (a mask source below another)
    int joins = -1;               ///< the reach this one flows into; -1 if the river ends here
    uint32_t entersAt = 0;        ///< the cell of reach `joins` it flows into (the confluence)
    uint32_t end = 0;             ///< where the river leaves the raster or enters a sink (outlet)
};

/// The rivers from a set of sources.
struct RiverNetwork {
    std::vector<RiverReach> reaches;  ///< one per distinct source, in increasing source index
    std::vector<uint32_t> ends;       ///< the distinct outlets, in increasing cell index
    /// Cells on some river.
    size_t CellCount() const;
    /// 1 on river cells, else 0 (width * height of the flow field).
    std::vector<uint8_t> Mask(const FlowField& flow) const;
    /// The full D8 path of reach r, from its source to its end (joined reaches followed).
    std::vector<uint32_t> PathOf(size_t r) const;
};

/// Traces the D8 path of every source (duplicates ignored) down to an outlet or sink cell
/// (see PathToOutlet). O(river cells + sources). Throws strata::Error on a source that is
/// nodata or outside the raster, or a sinks mask of the wrong size.
RiverNetwork TraceRivers(const FlowField& flow, std::vector<uint32_t> sources,
                         const std::vector<uint8_t>* sinks = nullptr);

/// TraceRivers from the channel heads of ChannelHeads(flow, minArea).
RiverNetwork ChannelNetwork(const FlowField& flow, double minArea,
                            const std::vector<uint8_t>* sinks = nullptr);

/// The main river of a network: its outlet is the network's end with the largest accumulation
/// (ties: the lowest index), and upstream of it the river follows, at every confluence, the
/// branch with the largest accumulation (Hack's main stream by area) up to a source. Cells
/// from that source to the outlet; empty for an empty network.
std::vector<uint32_t> MainRiver(const FlowField& flow, const RiverNetwork& network);

}  // namespace strata::hydro
