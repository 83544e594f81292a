// Colour maps: every 16th entry of matplotlib's 256-entry viridis/magma, linearly interpolated.
#include "render/colormap.h"

#include <algorithm>
#include <cmath>

namespace strata::render {
namespace {

// matplotlib _cm_listed.py (CC0, van der Walt & Smith), entries 0, 16, ..., 240, 255.
constexpr float kViridis[17][3] = {
    {0.267004f, 0.004874f, 0.329415f}, {0.282327f, 0.094955f, 0.417331f},
    {0.278826f, 0.175490f, 0.483397f}, {0.258965f, 0.251537f, 0.524736f},
    {0.229739f, 0.322361f, 0.545706f}, {0.199430f, 0.387607f, 0.554642f},
    {0.172719f, 0.448791f, 0.557885f}, {0.149039f, 0.508051f, 0.557250f},
    {0.127568f, 0.566949f, 0.550556f}, {0.120638f, 0.625828f, 0.533488f},
    {0.157851f, 0.683765f, 0.501686f}, {0.246070f, 0.738910f, 0.452024f},
    {0.369214f, 0.788888f, 0.382914f}, {0.515992f, 0.831158f, 0.294279f},
    {0.678489f, 0.863742f, 0.189503f}, {0.845561f, 0.887322f, 0.099702f},
    {0.993248f, 0.906157f, 0.143936f}};

constexpr float kMagma[17][3] = {
    {0.001462f, 0.000466f, 0.013866f}, {0.039608f, 0.031090f, 0.133515f},
    {0.113094f, 0.065492f, 0.276784f}, {0.211718f, 0.061992f, 0.418647f},
    {0.316654f, 0.071690f, 0.485380f}, {0.414709f, 0.110431f, 0.504662f},
    {0.512831f, 0.148179f, 0.507648f}, {0.613617f, 0.181811f, 0.498536f},
    {0.716387f, 0.214982f, 0.475290f}, {0.816914f, 0.255895f, 0.436461f},
    {0.904281f, 0.319610f, 0.388137f}, {0.960949f, 0.418323f, 0.359630f},
    {0.986700f, 0.535582f, 0.382210f}, {0.996096f, 0.653659f, 0.446213f},
    {0.996898f, 0.769591f, 0.534892f}, {0.992440f, 0.884330f, 0.640099f},
    {0.987053f, 0.991438f, 0.749504f}};

// Control points at table indices 0, 16, ..., 240 and 255 (the last step is 15, not 16).
Color3 Lookup(const float (&table)[17][3], double t) {
    const double index = std::clamp(t, 0.0, 1.0) * 255.0;
    const int k = std::min(int(index / 16.0), 15);
    const double k0 = 16.0 * k, k1 = k == 15 ? 255.0 : 16.0 * (k + 1);
    const double f = (index - k0) / (k1 - k0);
    Color3 out;
    for (int c = 0; c < 3; ++c) out[c] = float(table[k][c] + f * (table[k + 1][c] - table[k][c]));
    return out;
}

}  // namespace

Color3 MapColor(Colormap map, double t) {
    if (std::isnan(t)) return {0.5f, 0.5f, 0.5f};
    return Lookup(map == Colormap::kMagma ? kMagma : kViridis, t);
}

Color3 ElevationRamp(double t) {
    static constexpr float kStops[6][4] = {
        {0.00f, 0.32f, 0.52f, 0.30f}, {0.25f, 0.55f, 0.66f, 0.38f}, {0.50f, 0.80f, 0.72f, 0.47f},
        {0.70f, 0.62f, 0.46f, 0.32f}, {0.88f, 0.60f, 0.58f, 0.56f}, {1.00f, 0.95f, 0.95f, 0.95f}};
    if (std::isnan(t)) return {0.5f, 0.5f, 0.5f};
    t = std::clamp(t, 0.0, 1.0);
    int k = 0;
    while (k < 4 && t > kStops[k + 1][0]) ++k;
    const double f = (t - kStops[k][0]) / (kStops[k + 1][0] - kStops[k][0]);
    Color3 out;
    for (int c = 0; c < 3; ++c) {
        out[c] = float(kStops[k][c + 1] + f * (kStops[k + 1][c + 1] - kStops[k][c + 1]));
    }
    return out;
}

}  // namespace strata::render
