// Colour-scale bar: nice tick steps, tick label formatting, and drawing into an Image.
#include "render/scale_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/font.h"

namespace strata::render {
namespace {

// The step of 1, 2 or 5 x 10^k whose tick count over [lo, hi] is closest to `target`
// (the larger step on a tie).
double NiceStep(double lo, double hi, int target) {
    const double raw = (hi - lo) / std::max(target - 1, 1);
    if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double best = magnitude;
    int bestMiss = 1 << 30;
    for (double m : {10.0, 5.0, 2.0, 1.0, 0.5}) {
        const double step = m * magnitude;
        const int count = int(std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9)) + 1;
        if (std::abs(count - target) < bestMiss) {
            bestMiss = std::abs(count - target);
            best = step;
        }
    }
    return best;
}

struct Layout {
    int margin, barWidth, tick, titleHeight;
};

Layout MakeLayout(int s) { return {4 * s, 10 * s, 3 * s, (kGlyphHeight + 4) * s}; }

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int target) {
    std::vector<double> ticks;
    if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return ticks;
    const double step = NiceStep(lo, hi, target);
    const double eps = step * 1e-6;
    for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1.0) {
        const double v = k * step;
        ticks.push_back(std::fabs(v) < eps ? 0.0 : v);
    }
    return ticks;
}

std::string FormatTick(double value, double step) {
    const int decimals =
        step > 0.0 ? std::clamp(int(-std::floor(std::log10(step) + 1e-9)), 0, 6) : 0;
    if (std::fabs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
    char text[32];
    std::snprintf(text, sizeof(text), "%.*f", decimals, value);
    return text;
}

int ScaleBarWidth(double lo, double hi, const std::string& title, int textScale) {
    const int s = std::max(textScale, 1);
    const Layout l = MakeLayout(s);
    const std::vector<double> ticks = NiceTicks(lo, hi);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    int labels = 0;
    for (double t : ticks) labels = std::max(labels, TextWidth(FormatTick(t, step), s));
    return std::max(2 * l.margin + l.barWidth + l.tick + 2 * s + labels,
                    2 * l.margin + TextWidth(title, s));
}

void DrawScaleBar(Image& image, int x, int y, int /*w: the bar is left-aligned*/, int h,
                  Colormap map, double lo, double hi, const std::string& title, int textScale,
                  Rgba8 ink) {
    const int s = std::max(textScale, 1);
    const Layout l = MakeLayout(s);
    DrawText(image, x + l.margin, y + l.margin, title, ink, s);
    const int top = y + l.margin + l.titleHeight + (kGlyphHeight * s) / 2;
    const int bottom = y + h - l.margin - (kGlyphHeight * s) / 2 - 1;
    const int left = x + l.margin;
    if (bottom <= top) return;
    const double range = hi > lo ? hi - lo : 1.0;
    for (int row = top; row <= bottom; ++row) {
        const double t = double(bottom - row) / double(bottom - top);
        FillRect(image, left, row, l.barWidth, 1, ToRgba8(MapColor(map, t)));
    }
    FillRect(image, left - 1, top - 1, l.barWidth + 2, 1, ink);  // outline
    FillRect(image, left - 1, bottom + 1, l.barWidth + 2, 1, ink);
    FillRect(image, left - 1, top - 1, 1, bottom - top + 3, ink);
    FillRect(image, left + l.barWidth, top - 1, 1, bottom - top + 3, ink);
    const std::vector<double> ticks = NiceTicks(lo, hi);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    for (double value : ticks) {
        const int row = bottom - int(std::lround((value - lo) / range * (bottom - top)));
        FillRect(image, left + l.barWidth + 1, row, l.tick, std::max(1, s / 2), ink);
        DrawText(image, left + l.barWidth + 1 + l.tick + 2 * s, row - (kGlyphHeight * s) / 2,
                 FormatTick(value, step), ink, s);
    }
}

}  // namespace strata::render
