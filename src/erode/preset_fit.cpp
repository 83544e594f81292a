#include "src/erode/preset_fit.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/params/param_table.h"
#include "src/params/preset_io.h"
#include "src/scene/terrain_generators.h"

namespace strata {

namespace {

/// Below this the input is too flat to carry the preset's relief (a scale of 1e-3 would turn
/// its 6 m headland into 6 mm).
constexpr double kSmallestScale = 1e-3;

double Percentile(const std::vector<size_t>& histogram, size_t total, double fraction, double lo,
                  double binWidth) {
    const double target = fraction * double(total);
    double seen = 0.0;
    for (size_t b = 0; b < histogram.size(); ++b) {
        const double next = seen + double(histogram[b]);
        if (next >= target && histogram[b] > 0) {
            // Linear within the bin: the bin's share of the way to the target.
            const double within = (target - seen) / double(histogram[b]);
            return lo + (double(b) + within) * binWidth;
        }
        seen = next;
    }
    return lo + double(histogram.size()) * binWidth;
}

bool Scales(std::string_view key) {
    return !key.starts_with("terrain.") && !key.starts_with("input.") && key != "water.level" &&
           key != "water.lake_level" && !key.starts_with("water.river_");
}

}  // namespace

Relief MeasureRelief(const Heightfield& t, double heightOffset) {
    double lo = INFINITY, hi = -INFINITY;
    size_t count = 0;
    for (size_t i = 0; i < t.z.size(); ++i) {
        if (!t.valid[i]) continue;
        lo = std::min(lo, double(t.z[i]));
        hi = std::max(hi, double(t.z[i]));
        ++count;
    }
    if (count == 0) throw Error(t.sourcePath, "no valid heights: no relief to fit a preset to");
    if (!(hi > lo)) return {lo + heightOffset, lo + heightOffset};
    constexpr size_t kBins = 4096;
    const double width = (hi - lo) / double(kBins);
    std::vector<size_t> histogram(kBins, 0);
    for (size_t i = 0; i < t.z.size(); ++i) {
        if (!t.valid[i]) continue;
        const size_t b = std::min(kBins - 1, size_t((double(t.z[i]) - lo) / width));
        ++histogram[b];
    }
    Relief r;
    r.low = Percentile(histogram, count, 0.01, lo, width) + heightOffset;
    r.high = Percentile(histogram, count, 0.99, lo, width) + heightOffset;
    return r;
}

double FroudeExponent(std::string_view unit) {
    if (unit == "m") return 1.0;
    if (unit == "s" || unit == "m/s") return 0.5;
    // Densities stay: Froude similarity scales lengths and times, not the materials.
    if (unit == "m/s^2" || unit == "degrees" || unit == "-" || unit == "cells" || unit == "kg/m^3")
        return 0.0;
    if (unit == "m^2/s") return 1.5;
    if (unit == "m^2/s^2") return 1.0;
    if (unit == "km^2") return 2.0;
    if (unit == "m^3/s") return 2.5;
    throw std::logic_error("FroudeExponent: unit '" + std::string(unit) + "' is not classified");
}

void ScaleByFroude(SceneConfig& config, double s, double referenceLow, double inputLow) {
    auto scale = [s](double& value, std::string_view unit) {
        value *= std::pow(s, FroudeExponent(unit));
    };
    for (const SceneParam& p : SceneParams()) {
        if (p.Type() != ParamType::Double || !Scales(p.key)) continue;
        scale(*std::get<double*>(p.field(config)), p.unit);
    }
    config.water.level = inputLow + s * (config.water.level - referenceLow);
    if (config.water.lakeLevel != 0.0)  // 0 = auto
        config.water.lakeLevel = inputLow + s * (config.water.lakeLevel - referenceLow);
    const bool paper = config.sim.dissolutionModel == DissolutionModel::Paper;
    for (LayerSpec& layer : config.layers) {
        for (const LayerParam& p : LayerParams()) {
            if (p.Type() != ParamType::Double || !p.UsedBy(layer)) continue;
            double& value = *std::get<double*>(p.field(layer));
            if (p.key == "top")
                value = inputLow + s * (value - referenceLow);
            else if (p.key == "activation_energy" && paper)
                value *= std::pow(s, 1.5);  // m^2/s under `paper`, see the header
            else
                scale(value, p.unit);
        }
    }
}

PresetFit FitPresetToTerrain(SceneConfig& preset, const SceneConfig& configured,
                             const Heightfield& terrain) {
    PresetFit fit;
    const std::string& mode = configured.input.fit;
    if (mode != "auto" && mode != "relief" && mode != "none")
        throw UsageError("input.fit", "expected auto, relief or none, got '" + mode + "'");
    const bool hasTerrain = !configured.terrain.kind.empty();
    const bool rasterTops =
        std::any_of(configured.layers.begin(), configured.layers.end(),
                    [](const LayerSpec& l) { return l.topKind == LayerTopKind::Raster; });
    if (mode == "none") {
        fit.reason = "input.fit = none: the preset's heights and sizes as written";
        return fit;
    }
    if (!hasTerrain || rasterTops) {
        const std::string why = !hasTerrain ? "the preset has no built-in terrain to scale from"
                                            : "a layer's top is a raster of this terrain's heights";
        if (mode == "relief") throw UsageError("input.fit", "cannot fit by relief: " + why);
        fit.reason = "preset used as written (" + why + ")";
        return fit;
    }
    fit.reference = MeasureRelief(GenerateTerrain(configured.terrain, configured.seed), 0.0);
    fit.input = MeasureRelief(terrain, configured.input.heightOffset);
    fit.scale = fit.input.Span() / fit.reference.Span();
    if (!(fit.scale >= kSmallestScale))
        throw Error(terrain.sourcePath,
                    "relief (1st to 99th percentile) is " + FormatNumber(fit.input.Span(), 3) +
                        " m: too flat to fit preset '" + configured.name + "' (" +
                        FormatNumber(fit.reference.Span(), 3) +
                        " m of relief); give --set input.fit=none with a water.level");
    // The activation energies scale by the model the run uses (--set may change it).
    preset.sim.dissolutionModel = configured.sim.dissolutionModel;
    ScaleByFroude(preset, fit.scale, fit.reference.low, fit.input.low);
    fit.hardnessScale =
        std::pow(fit.scale, preset.sim.dissolutionModel == DissolutionModel::Paper ? 1.5 : 1.0);
    preset.input.fit = "none";  // the effective config is fitted already: reruns keep it
    fit.applied = true;
    fit.reason = "preset fitted to the terrain's relief";
    return fit;
}

PresetFit FitToInput(SceneConfig& config, const std::string& presetName,
                     const std::function<void(SceneConfig&)>& applyOptions,
                     const Heightfield& terrain) {
    SceneConfig preset = LoadPreset(presetName);
    const PresetFit fit = FitPresetToTerrain(preset, config, terrain);
    if (!fit.applied) return fit;
    applyOptions(preset);
    preset.input.fit = "none";
    config = std::move(preset);
    return fit;
}

std::string PresetFit::Text() const {
    if (!applied) return reason;
    std::ostringstream s;
    s << reason << ": scale " << FormatNumber(scale, 4) << " (relief " << FormatNumber(input.low, 5)
      << ".." << FormatNumber(input.high, 5) << " m against the "
      << "preset's " << FormatNumber(reference.low, 4) << ".." << FormatNumber(reference.high, 4)
      << " m, 1st to 99th percentile); Froude similarity: lengths x" << FormatNumber(scale, 4)
      << ", times and speeds x" << FormatNumber(std::sqrt(scale), 4) << ", hardness x"
      << FormatNumber(hardnessScale, 4) << " (--set values are used as given)";
    return s.str();
}

}  // namespace strata
