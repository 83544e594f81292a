// Channel network extraction and river tracing on D8 directions.
#include "src/hydro/river_network.h"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "src/common/error.h"

namespace strata::hydro {

namespace {

void CheckMaskSize(const FlowField& flow, size_t size, const char* what) {
    if (size != flow.CellCount())
        throw Error(what, "the mask has " + std::to_string(size) + " cells, the flow field " +
                              std::to_string(flow.CellCount()));
}

bool InSink(const std::vector<uint8_t>* sinks, size_t i) { return sinks && (*sinks)[i] != 0; }

}  // namespace

std::vector<uint8_t> ChannelMask(const FlowField& flow, double minArea) {
    std::vector<uint8_t> channel(flow.CellCount(), 0);
    for (size_t i = 0; i < channel.size(); ++i)
        channel[i] = flow.accumulation[i] > 0 && flow.ContributingArea(i) >= minArea;
    return channel;
}

std::vector<uint32_t> ChannelHeads(const FlowField& flow, double minArea) {
    // 1 = channel, 2 = a channel cell drains into it (not a head).
    std::vector<uint8_t> state = ChannelMask(flow, minArea);
    for (size_t i = 0; i < state.size(); ++i) {
        if (!state[i]) continue;
        if (const auto r = flow.Receiver(i)) state[*r] = 2;  // accumulation grows: r is channel
    }
    std::vector<uint32_t> heads;
    for (size_t i = 0; i < state.size(); ++i)
        if (state[i] == 1) heads.push_back(uint32_t(i));
    return heads;
}

std::vector<uint32_t> SourcesFromMask(const FlowField& flow, const std::vector<float>& mask) {
    CheckMaskSize(flow, mask.size(), "river source mask");
    std::vector<uint32_t> sources;
    for (size_t i = 0; i < mask.size(); ++i)
        if (mask[i] > 0.0f && flow.direction[i] != kD8NoData) sources.push_back(uint32_t(i));
    return sources;
}

std::vector<uint32_t> PathToOutlet(const FlowField& flow, uint32_t start,
                                   const std::vector<uint8_t>* sinks) {
    if (sinks) CheckMaskSize(flow, sinks->size(), "river sinks");
    std::vector<uint32_t> path{start};
    size_t c = start;
    while (!InSink(sinks, c)) {
        const auto r = flow.Receiver(c);
        if (!r) break;
        c = *r;
        path.push_back(uint32_t(c));
    }
    return path;
}

size_t RiverNetwork::CellCount() const {
    size_t n = 0;
    for (const RiverReach& r : reaches) n += r.cells.size();
    return n;
}

std::vector<uint8_t> RiverNetwork::Mask(const FlowField& flow) const {
    std::vector<uint8_t> mask(flow.CellCount(), 0);
    for (const RiverReach& r : reaches)
        for (uint32_t c : r.cells) mask[c] = 1;
    return mask;
}

std::vector<uint32_t> RiverNetwork::PathOf(size_t r) const {
    std::vector<uint32_t> path(reaches[r].cells);
    for (const RiverReach* k = &reaches[r]; k->joins >= 0;) {
        const RiverReach& next = reaches[size_t(k->joins)];
        const auto from = std::find(next.cells.begin(), next.cells.end(), k->entersAt);
        path.insert(path.end(), from, next.cells.end());
        k = &next;
    }
    return path;
}

RiverNetwork TraceRivers(const FlowField& flow, std::vector<uint32_t> sources,
                         const std::vector<uint8_t>* sinks) {
    const size_t n = flow.CellCount();
    if (sinks) CheckMaskSize(flow, sinks->size(), "river sinks");
    std::sort(sources.begin(), sources.end());
    sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
    for (uint32_t s : sources)
        if (s >= n || flow.direction[s] == kD8NoData)
            throw Error("river sources", "source cell " + std::to_string(s) +
                                             (s >= n ? " is outside the raster" : " is nodata"));

    RiverNetwork net;
    net.reaches.resize(sources.size());
    std::vector<uint8_t> traced(n, 0);
    std::vector<uint8_t> endsHere(sources.size(), 0);  // else the reach joins another
    // Confluence cells -> the reach that contains them, filled in once all are traced.
    std::unordered_map<uint32_t, int> reachAt;
    for (size_t k = 0; k < sources.size(); ++k) {
        RiverReach& reach = net.reaches[k];
        reach.source = sources[k];
        size_t c = sources[k];
        if (traced[c]) {
            reach.entersAt = uint32_t(c);
            reachAt.emplace(uint32_t(c), -1);
            continue;
        }
        while (true) {
            traced[c] = 1;
            reach.cells.push_back(uint32_t(c));
            const auto r = flow.Receiver(c);
            if (InSink(sinks, c) || !r) {
                reach.end = uint32_t(c);
                endsHere[k] = 1;
                break;
            }
            if (traced[*r]) {
                reach.entersAt = uint32_t(*r);
                reachAt.emplace(uint32_t(*r), -1);
                break;
            }
            c = *r;
        }
    }
    for (size_t k = 0; k < net.reaches.size(); ++k)
        for (uint32_t c : net.reaches[k].cells)
            if (auto it = reachAt.find(c); it != reachAt.end()) it->second = int(k);
    // A reach joins one traced before it (a lower index), so one pass in order resolves ends.
    for (size_t k = 0; k < net.reaches.size(); ++k) {
        RiverReach& reach = net.reaches[k];
        if (!endsHere[k]) {
            reach.joins = reachAt.at(reach.entersAt);
            reach.end = net.reaches[size_t(reach.joins)].end;
        } else {
            net.ends.push_back(reach.end);
        }
    }
    std::sort(net.ends.begin(), net.ends.end());
    return net;
}

RiverNetwork ChannelNetwork(const FlowField& flow, double minArea,
                            const std::vector<uint8_t>* sinks) {
    return TraceRivers(flow, ChannelHeads(flow, minArea), sinks);
}

std::vector<uint32_t> MainRiver(const FlowField& flow, const RiverNetwork& network) {
    if (network.ends.empty()) return {};
    uint32_t outlet = network.ends.front();
    for (uint32_t e : network.ends)
        if (flow.accumulation[e] > flow.accumulation[outlet]) outlet = e;
    // Upstream from the outlet through river cells, always into the largest tributary.
    const std::vector<uint8_t> river = network.Mask(flow);
    const Grid grid(flow.width, flow.height);
    std::vector<uint32_t> upstream{outlet};
    size_t c = outlet;
    while (true) {
        const int col = int(c % size_t(flow.width)), row = int(c / size_t(flow.width));
        std::optional<size_t> best;
        for (uint8_t d = 0; d < 8; ++d) {
            const int nc = col + kD8Cols[d], nr = row + kD8Rows[d];
            if (!grid.Inside(nc, nr)) continue;
            const size_t m = size_t(nr) * size_t(flow.width) + size_t(nc);
            if (!river[m] || flow.direction[m] != OppositeD8(d)) continue;  // m drains to c?
            if (!best || flow.accumulation[m] > flow.accumulation[*best] ||
                (flow.accumulation[m] == flow.accumulation[*best] && m < *best))
                best = m;
        }
        if (!best) break;
        c = *best;
        upstream.push_back(uint32_t(c));
    }
    return {upstream.rbegin(), upstream.rend()};
}

}  // namespace strata::hydro
