// Fitting a preset to an input heightfield: a preset describes a look, its built-in terrain
// gives its size, and Froude similarity carries it to a terrain of any size.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "src/scene/scene_config.h"
#include "src/terrain/heightfield.h"

namespace strata {

/// The height range that describes a terrain's relief: the 1st and 99th percentiles of its
/// valid heights (plus `heightOffset`), so that a spike or a pit of a few cells does not set
/// the scale. From a 4096-bin histogram: O(cells), no copy of the heights.
struct Relief {
    double low = 0.0, high = 0.0;
    double Span() const { return high - low; }
};
Relief MeasureRelief(const Heightfield& terrain, double heightOffset);

/// The power of the length scale s by which a quantity of this unit scales under Froude
/// similarity (gravity unchanged: velocity ~ s^1/2, time ~ s^1/2, acceleration ~ s^0):
/// "m" 1, "s" and "m/s" 1/2, "m/s^2" 0, "m^2/s" 3/2, "m^2/s^2" 1, "degrees", "-" and "kg/m^3"
/// (the rock stays rock) 0.
/// Throws std::logic_error for a unit it does not know (a new key must be classified).
double FroudeExponent(std::string_view unit);

/// Scales every dimensional key of `config` by Froude similarity with length scale `s`, and
/// maps elevations (water.level, layer tops) affinely, z -> low + s (z - referenceLow), so the
/// reference terrain's relief lands on the input's. Left alone: the built-in terrain's own
/// keys (terrain.*), the input's (input.*), and the viscosity and activation energies'
/// special cases below.
/// - Viscosity (m^2/s) scales as s^3/2: sim.viscosity is the surf's eddy viscosity, and a
///   mixing-length eddy viscosity is l u ~ s s^1/2; it keeps the Reynolds number.
/// - Activation energy: under the `surface` model E0 is compared with 1/2 u^2 (m^2/s^2, s^1);
///   under `paper` it is the excitation accumulated over time, integral of v^2 dt (m^2/s,
///   s^3/2: the collision energy a face receives grows as L^3/2).
void ScaleByFroude(SceneConfig& config, double s, double referenceLow, double inputLow);

/// What FitPresetToTerrain did, for the run's messages and summary.
struct PresetFit {
    bool applied = false;
    double scale = 1.0;
    double hardnessScale = 1.0;  ///< s (surface model) or s^3/2 (paper)
    Relief reference, input;
    std::string reason;  ///< why it was or was not applied
    std::string Text() const;
};

/// input.fit = "auto" | "relief" | "none". "relief" scales `preset` (the preset as loaded,
/// before --set) from its built-in terrain's relief to `terrain`'s; "auto" does so when the
/// preset has a built-in terrain and no raster layer tops, else it is "none" (the preset as
/// written, absolute heights). `fitMode` and the activation energies' model are read from
/// `configured` (the preset with --set applied). `preset` is changed in place; the caller
/// applies --set again afterwards, so what a user sets is what the run uses.
PresetFit FitPresetToTerrain(SceneConfig& preset, const SceneConfig& configured,
                             const Heightfield& terrain);

/// The callers' form: `config` is preset `presetName` with the caller's options applied by
/// `applyOptions` (--set, --seed, ...). When the fit applies, `config` becomes the fitted
/// preset with `applyOptions` applied again (input.fit then "none": the effective config is
/// fitted once); otherwise it is left as it is.
PresetFit FitToInput(SceneConfig& config, const std::string& presetName,
                     const std::function<void(SceneConfig&)>& applyOptions,
                     const Heightfield& terrain);

}  // namespace strata
