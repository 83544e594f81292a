// The parameter table rows, value formatting and locale-independent parsing.
#include "src/params/param_table.h"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "cuda/config_choices.h"
#include "src/common/choice.h"
#include "src/common/error.h"

namespace strata {

namespace {

constexpr SceneParam kSceneParams[] = {
    {"name", "-", "Scene name, used in reports and output metadata",
     [](SceneConfig& c) -> ParamRef { return &c.name; }},
    {"description", "-", "One line for `strata presets list`",
     [](SceneConfig& c) -> ParamRef { return &c.description; }},
    {"seed", "-", "Seed of the layer-top noise (same seed, same strata)",
     [](SceneConfig& c) -> ParamRef { return &c.seed; }},
    {"terrain.generator", "-",
     "Built-in terrain: \"\" (the input heightfield) | headland | sea-stacks | stack-arch | mesa | "
     "canyon | river-bed",
     [](SceneConfig& c) -> ParamRef { return &c.terrain.kind; }},
    {"terrain.size_x", "m", "Generated terrain extent along x",
     [](SceneConfig& c) -> ParamRef { return &c.terrain.sizeX; }},
    {"terrain.size_y", "m", "Generated terrain extent along y",
     [](SceneConfig& c) -> ParamRef { return &c.terrain.sizeY; }},
    {"terrain.cell_size", "m", "Cell size of the generated heightfield",
     [](SceneConfig& c) -> ParamRef { return &c.terrain.cellSize; }},
    {"terrain.base", "m", "Seabed / valley floor height of the generated terrain",
     [](SceneConfig& c) -> ParamRef { return &c.terrain.base; }},
    {"terrain.height", "m", "Land / feature top height of the generated terrain",
     [](SceneConfig& c) -> ParamRef { return &c.terrain.height; }},
    {"terrain.width", "m", "Feature width: headland tip, mesa, canyon",
     [](SceneConfig& c) -> ParamRef { return &c.terrain.width; }},
    {"terrain.neck", "m", "Narrowest width of a headland (where an arch may open)",
     [](SceneConfig& c) -> ParamRef { return &c.terrain.neck; }},
    {"water.level", "m", "Still-water level, in local terrain heights",
     [](SceneConfig& c) -> ParamRef { return &c.water.level; }},
    {"water.splash_height", "m",
     "Rock higher than level + splash_height is never reached by water: not simulated",
     [](SceneConfig& c) -> ParamRef { return &c.water.splashHeight; }},
    {"water.fill", "-",
     "Where water fills below the level: sea (connected to the terrain's edge; closed pits stay "
     "dry) | all (every column below it) | lake (connected to water.lake_col, lake_row, up to "
     "water.lake_level) | river (a channel down the input's D8 path from water.river_source: "
     "only the channel and its banks are simulated; water.level is unused)",
     [](SceneConfig& c) -> ParamRef { return &c.water.fill; }},
    {"water.lake_col", "-",
     "Lake seed: column of a cell in the input raster (0-based; `strata info` lists closed "
     "basins)",
     [](SceneConfig& c) -> ParamRef { return &c.water.lakeCol; }},
    {"water.lake_row", "-", "Lake seed: row of that cell (0 = the raster's first, northern row)",
     [](SceneConfig& c) -> ParamRef { return &c.water.lakeRow; }},
    {"water.lake_level", "m",
     "Lake surface height; \"auto\" = the spill height of the seed's basin (a lake full to its "
     "outlet)",
     [](SceneConfig& c) -> ParamRef { return &c.water.lakeLevel; }, std::nullopt, false, true},
    {"water.river_source", "-",
     "River sources (water.fill = river): main (the head of the main river by drainage area) | "
     "area (every channel head whose drainage area reaches water.river_min_area) | mask (the "
     "cells > 0 of water.river_mask)",
     [](SceneConfig& c) -> ParamRef { return &c.water.river.source; }},
    {"water.river_mask", "-",
     "Raster of river sources (water.river_source = mask): the input's size (as read, after "
     "-srcwin), cells > 0 are sources",
     [](SceneConfig& c) -> ParamRef { return &c.water.river.mask; }},
    {"water.river_min_area", "km^2",
     "Drainage area where a channel begins (D8 flow accumulation on the depression-filled "
     "input); > 0, at least one input cell",
     [](SceneConfig& c) -> ParamRef { return &c.water.river.minArea; }},
    {"water.river_discharge", "m^3/s",
     "Discharge entering at each source (> 0; required for water.fill = river); a stretch below "
     "k sources carries k times it. Taken as given, not scaled by input.fit",
     [](SceneConfig& c) -> ParamRef { return &c.water.river.discharge; }},
    {"water.river_width", "m",
     "Channel width; \"auto\" = 4 Q^0.5 (Leopold & Maddock's downstream exponent b = 0.5, Q in "
     "m^3/s); >= 0",
     [](SceneConfig& c) -> ParamRef { return &c.water.river.width; }, std::nullopt, false, true},
    {"water.river_depth", "m",
     "Channel depth of the starting water and the inflow; \"auto\" = 0.3 Q^0.4 (Leopold & "
     "Maddock's f = 0.4); >= 0",
     [](SceneConfig& c) -> ParamRef { return &c.water.river.depth; }, std::nullopt, false, true},
    {"water.river_bank_width", "m",
     "Bank simulated each side of the channel (rock only); \"auto\" = the channel width; >= 0",
     [](SceneConfig& c) -> ParamRef { return &c.water.river.bankWidth; }, std::nullopt, false,
     true},
    {"forces.wave_amplitude", "m/s^2", "Peak oscillating wave acceleration (0 = no waves)",
     [](SceneConfig& c) -> ParamRef { return &c.forces.waveAmplitude; }},
    {"forces.wave_period", "s", "Wave period",
     [](SceneConfig& c) -> ParamRef { return &c.forces.wavePeriod; }},
    {"forces.wave_direction", "degrees", "Direction waves travel, clockwise from +y (90 = +x)",
     [](SceneConfig& c) -> ParamRef { return &c.forces.waveDirection; }},
    {"forces.current_acceleration", "m/s^2", "Acceleration driving the current (0 = none)",
     [](SceneConfig& c) -> ParamRef { return &c.forces.currentAcceleration; }},
    {"forces.current_speed", "m/s", "Speed the current settles at",
     [](SceneConfig& c) -> ParamRef { return &c.forces.currentSpeed; }},
    {"forces.current_direction", "degrees",
     "Direction the current flows, clockwise from +y (90 = +x)",
     [](SceneConfig& c) -> ParamRef { return &c.forces.currentDirection; }},
    {"forces.periodic", "-", "Periodic boundaries along the current (a river channel)",
     [](SceneConfig& c) -> ParamRef { return &c.forces.periodic; }},
    {"sim.spacing", "m",
     "Fluid particle spacing: the resolution of the simulation; \"auto\" = the finest whose "
     "scene fits sim.max_particles (the default on input heightfields)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.spacing; }, std::nullopt, false, true},
    {"sim.max_particles", "-",
     "Particle budget of sim.spacing = \"auto\" (0 = the backend's default: cpu 400000, "
     "~0.7 s per step on 2 cores; cuda: the GPU's memory)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.maxParticles; }},
    {"sim.solute_spacing", "m", "Rock particle lattice spacing (0 = sim.spacing)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.soluteSpacing; }},
    {"sim.duration", "s", "Simulated time",
     [](SceneConfig& c) -> ParamRef { return &c.sim.duration; }},
    {"sim.erosion_depth", "m", "Rock is sampled this deep below any surface water can reach",
     [](SceneConfig& c) -> ParamRef { return &c.sim.erosionDepth; }, std::nullopt, false, false,
     kPositive},
    {"sim.max_speed", "m/s", "Largest expected flow speed: sets the sound speed and time step",
     [](SceneConfig& c) -> ParamRef { return &c.sim.maxSpeed; }},
    {"sim.viscosity", "m^2/s",
     "Kinematic viscosity of the water (also the no-slip friction of the box walls; rock is "
     "free-slip): the same at every spacing, so refining keeps the Reynolds number",
     [](SceneConfig& c) -> ParamRef { return &c.sim.viscosity; }, std::nullopt, false, false,
     kNonNegative},
    {"sim.artificial_viscosity", "-",
     "Monaghan alpha of the artificial viscosity (acts as alpha h c0 / 10: falls with the "
     "spacing; only what stability needs)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.artificialViscosity; }, std::nullopt, false,
     false, kNonNegative},
    {"sim.cfl", "-",
     "CFL number: wcsph dt <= cfl h / (c0 + vmax), dfsph dt <= cfl spacing / vmax; smaller is "
     "slower and more accurate",
     [](SceneConfig& c) -> ParamRef { return &c.sim.cfl; }, std::nullopt, false, false,
     ValueRange{0.0, 1.0, true, false}},
    {"sim.solver", "-",
     "Pressure solver: wcsph (weakly compressible, explicit) or dfsph (divergence-free, "
     "iterative, larger steps)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.solver; }},
    {"sim.dt_max", "s", "Largest time step, whatever the CFL condition allows",
     [](SceneConfig& c) -> ParamRef { return &c.sim.dtMax; }, std::nullopt, false, false,
     kPositive},
    {"sim.frame_interval", "s", "Time between time-lapse frames (0 = none)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.frameInterval; }},
    {"sim.checkpoint_interval", "s",
     "Wall-clock time between checkpoints of a run given --checkpoint DIR (0 = after every "
     "step); changes no simulated result, so a run may resume with another",
     [](SceneConfig& c) -> ParamRef { return &c.sim.checkpointInterval; }, std::nullopt, false,
     false, kNonNegative},
    {"sim.dissolution", "-", "Erode rock (false: water only)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.dissolution; }},
    {"sim.epsilon", "m/s", "Thermal term of the excitation (paper's Eq. 3)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.epsilon; }},
    {"sim.dissolution_model", "-",
     "surface: faces recede at Z exp(-E0 / e), e = 1/2 u^2 of the water at the rock (converges "
     "with the spacing); paper: Jiang et al.'s Eq. 2-4 as written (E0 in m^2/s)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.dissolutionModel; }},
    {"sim.dissolution_rate", "m/s",
     "surface model: Z, the speed a face recedes at under water far more energetic than E0",
     [](SceneConfig& c) -> ParamRef { return &c.sim.dissolutionRate; }, std::nullopt, false, false,
     kPositive},
    {"sim.face_filter_radius", "m",
     "surface model: radius over which the water's velocity at a face is averaged (0 = the SPH "
     "kernel's, 2 sim.spacing); a fixed length measures the flow at the same distance from the "
     "rock at every spacing",
     [](SceneConfig& c) -> ParamRef { return &c.sim.faceFilterRadius; }, std::nullopt, false, false,
     kNonNegative},
    {"sim.rigid_bodies", "-",
     "Rock cut loose (joined to neither the fixed rock nor the walls) falls and moves as rigid "
     "bodies in the water (wcsph; false or dfsph: it stays where it came loose)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.rigidBodies; }},
    {"sim.rock_density", "kg/m^3", "Density of the rock's loose pieces",
     [](SceneConfig& c) -> ParamRef { return &c.sim.rockDensity; }, std::nullopt, false, false,
     kPositive},
    {"sim.bodies_sleep", "-",
     "A loose piece at rest sleeps: no contact sub-steps until the water's load, the ground "
     "under it or another body would move it (false: every piece is integrated at every step)",
     [](SceneConfig& c) -> ParamRef { return &c.sim.bodiesSleep; }},
    {"input.band", "-", "Band of the input raster (1-based)",
     [](SceneConfig& c) -> ParamRef { return &c.input.band; }},
    {"input.vertical_min", "m", "Height of value 0 in PNG / integer rasters (min = max = 0: unset)",
     [](SceneConfig& c) -> ParamRef { return &c.input.verticalMin; }},
    {"input.vertical_max", "m", "Height of the largest value in PNG / integer rasters",
     [](SceneConfig& c) -> ParamRef { return &c.input.verticalMax; }},
    {"input.raw_width", "cells", "Width of a headerless .r16 / .r32 input (0: unset)",
     [](SceneConfig& c) -> ParamRef { return &c.input.rawWidth; }},
    {"input.raw_height", "cells", "Height (rows) of a headerless .r16 / .r32 input (0: unset)",
     [](SceneConfig& c) -> ParamRef { return &c.input.rawHeight; }},
    {"input.cell_size", "m", "Metres per cell of a .r16 / .r32 input (GDAL rasters: their own)",
     [](SceneConfig& c) -> ParamRef { return &c.input.cellSize; }, std::nullopt, false, false,
     kPositive},
    {"input.height_offset", "m", "Added to input heights so that water.level applies",
     [](SceneConfig& c) -> ParamRef { return &c.input.heightOffset; }},
    {"input.fit", "-",
     "auto | relief | none: relief scales the preset from its built-in terrain's relief to the "
     "input's (Froude similarity); auto does when the preset has one; none: heights as written",
     [](SceneConfig& c) -> ParamRef { return &c.input.fit; }},
};

constexpr LayerParam kLayerParams[] = {
    {"name", "-", "Layer name (reports, masks, legends)",
     [](LayerSpec& l) -> ParamRef { return &l.name; }},
    {"colour", "-", "Linear RGB in [0, 1] for renders and legends",
     [](LayerSpec& l) -> ParamRef { return &l.colour; }},
    {"activation_energy", "m^2/s^2",
     "Hardness E0: a face recedes at Z exp(-E0 / e), e = 1/2 u^2 the kinetic energy (J/kg) of "
     "the water at it (model paper: excitation in m^2/s a particle gathers before it goes)",
     [](LayerSpec& l) -> ParamRef { return &l.activationEnergy; }},
    {"erodible", "-", "false for the bedrock, the last layer, which never erodes",
     [](LayerSpec& l) -> ParamRef { return &l.erodible; }},
    {"thickness", "m",
     "Layer thickness: a layer below that gives no top of its own starts this far down",
     [](LayerSpec& l) -> ParamRef { return &l.thickness; }},
    {"top", "m",
     "Top elevation at the terrain's local origin (default: the layer above's top minus its "
     "thickness)",
     [](LayerSpec& l) -> ParamRef { return &l.topElevation; }, LayerTopKind::Elevation, true},
    {"dip", "degrees", "Tilt of a `top` surface",
     [](LayerSpec& l) -> ParamRef { return &l.dipDegrees; }, LayerTopKind::Elevation},
    {"dip_direction", "degrees", "Azimuth a `top` surface descends towards (0 = +y, 90 = +x)",
     [](LayerSpec& l) -> ParamRef { return &l.dipDirectionDegrees; }, LayerTopKind::Elevation},
    {"top_raster", "-", "Raster of top elevations on the terrain's grid (path), instead of top",
     [](LayerSpec& l) -> ParamRef { return &l.rasterPath; }, LayerTopKind::Raster, true},
    {"noise_amplitude", "m", "Seeded value noise warping the layer's top (0 = flat)",
     [](LayerSpec& l) -> ParamRef { return &l.noiseAmplitude; }},
    {"noise_wavelength", "m", "Wavelength of that noise",
     [](LayerSpec& l) -> ParamRef { return &l.noiseWavelength; }},
};

std::string_view Trim(std::string_view s) {
    const size_t b = s.find_first_not_of(" \t");
    if (b == std::string_view::npos) return {};
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

/// Parses all of `text` as a T (arithmetic) with std::from_chars; TOML's leading '+' is allowed.
template <class T>
std::optional<T> ParseNumber(std::string_view text) {
    text = Trim(text);
    if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    if constexpr (std::is_floating_point_v<T>)
        if (!std::isfinite(value)) return std::nullopt;
    return value;
}

template <class T>
std::string ShortestText(T value) {
    char text[40];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, value);
    std::string s(text, ec == std::errc() ? end : text);
    if (std::isfinite(value) && s.find_first_of(".en") == std::string::npos) s += ".0";
    return s;
}

/// The names of a Choice field's enum and what messages call it.
template <class E>
struct EnumChoices;
template <>
struct EnumChoices<PressureSolver> {
    static constexpr const auto& names = kPressureSolvers;
    static constexpr const char* what = "pressure solver";
};
template <>
struct EnumChoices<DissolutionModel> {
    static constexpr const auto& names = kDissolutionModels;
    static constexpr const char* what = "dissolution model";
};

struct Formatter {
    template <class E>
    requires std::is_enum_v<E> std::string operator()(const E* v) const {
        return QuoteTomlString(ChoiceName(EnumChoices<E>::names, *v, ""));
    }
    std::string operator()(const double* v) const { return FormatDouble(*v); }
    std::string operator()(const int* v) const { return std::to_string(*v); }
    std::string operator()(const bool* v) const { return *v ? "true" : "false"; }
    std::string operator()(const std::string* v) const { return QuoteTomlString(*v); }
    std::string operator()(const uint32_t* v) const { return std::to_string(*v); }
    std::string operator()(const std::array<float, 3>* v) const {
        return "[" + ShortestText((*v)[0]) + ", " + ShortestText((*v)[1]) + ", " +
               ShortestText((*v)[2]) + "]";
    }
};

/// The text of a TOML string literal ("..." or '...'), else `text` itself.
std::string StringValue(std::string_view text) {
    const std::string_view t = Trim(text);
    if (!t.empty() && (t[0] == '"' || t[0] == '\'')) {
        try {
            const toml::table parsed = toml::parse("v = " + std::string(t));
            if (const auto s = parsed["v"].value<std::string>()) return *s;
        } catch (const toml::parse_error&) {
            // not a complete literal: taken verbatim below
        }
    }
    return std::string(text);
}

std::optional<std::array<float, 3>> ParseColour(std::string_view text) {
    text = Trim(text);
    if (text.size() >= 2 && text.front() == '[' && text.back() == ']')
        text = text.substr(1, text.size() - 2);
    std::array<float, 3> colour{};
    for (size_t i = 0; i < 3; ++i) {
        const size_t comma = text.find(',');
        if ((i < 2) == (comma == std::string_view::npos)) return std::nullopt;
        const auto c = ParseNumber<float>(text.substr(0, comma));
        if (!c || *c < 0.0f || *c > 1.0f) return std::nullopt;
        colour[i] = *c;
        text = i < 2 ? text.substr(comma + 1) : std::string_view{};
    }
    return colour;
}

/// Cuts `text` to `width` characters, marking the cut with "...".
std::string Clip(const std::string& text, size_t width) {
    return text.size() <= width ? text : text.substr(0, width - 3) + "...";
}

std::string Pad(const std::string& text, size_t width) {
    return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

/// Where layer i's top lies: "terrain surface", "1.5 m below sand", "top 3.0 m, dip 2.0 ...".
std::string LayerTop(const std::vector<LayerSpec>& layers, size_t i) {
    const LayerSpec& l = layers[i];
    std::string g;
    if (i == 0) {
        g = "terrain surface";
    } else if (l.topKind == LayerTopKind::FromAbove) {
        g = FormatDouble(layers[i - 1].thickness) + " m below the top of " + layers[i - 1].name;
    } else if (l.topKind == LayerTopKind::Elevation) {
        g = "top " + FormatDouble(l.topElevation) + " m";
        if (l.dipDegrees != 0.0)
            g += ", dip " + FormatDouble(l.dipDegrees) + " degrees towards " +
                 FormatDouble(l.dipDirectionDegrees) + " degrees";
    } else {
        g = "top_raster " + QuoteTomlString(l.rasterPath);
    }
    if (l.noiseAmplitude != 0.0 && i > 0)
        g += ", noise " + FormatDouble(l.noiseAmplitude) + " m over " +
             FormatDouble(l.noiseWavelength) + " m";
    return g;
}

/// One line per key: key, default, unit, meaning.
template <class Record>
std::string KeyRows(std::span<const ParamRow<Record>> rows) {
    std::string text;
    for (const ParamRow<Record>& p : rows)
        text += "  " + Pad(std::string(p.key), 30) + Pad(Clip(p.Default(), 16), 18) +
                Pad(std::string(p.unit), 9) + std::string(p.meaning) + "\n";
    return text;
}

std::string KeyHeader() {
    return "  " + Pad("key", 30) + Pad("default", 18) + Pad("unit", 9) + "meaning\n";
}

std::string SceneKeyHelp() {
    return "Preset keys (--set KEY=VALUE):\n" + KeyHeader() + KeyRows(SceneParams());
}

std::string LayerKeyHelp() {
    return "Layer keys (one [[layers]] table per layer, top to bottom; --set layers[I].KEY=VALUE "
           "or layers.NAME.KEY=VALUE):\n" +
           KeyHeader() + KeyRows(LayerParams());
}

}  // namespace

template <class Record>
ParamType ParamRow<Record>::Type() const {
    Record probe;
    const size_t index = field(probe).index();
    return index < size_t(ParamType::Choice) ? ParamType(index) : ParamType::Choice;
}

template <class Record>
std::string ParamRow<Record>::Choices() const {
    Record probe;
    return std::visit(
        [](auto* f) -> std::string {
            using T = std::remove_pointer_t<decltype(f)>;
            if constexpr (std::is_enum_v<T>)
                return ChoiceList(EnumChoices<T>::names);
            else
                return "";
        },
        field(probe));
}

template <class Record>
std::string ParamRow<Record>::Get(const Record& record) const {
    if (acceptsAuto) {
        const ParamRef ref = field(const_cast<Record&>(record));
        if (std::holds_alternative<double*>(ref) && *std::get<double*>(ref) == 0.0)
            return "\"auto\"";
    }
    // The accessor serves reading and writing; reading leaves the record unchanged.
    return std::visit(Formatter{}, field(const_cast<Record&>(record)));
}

template <class Record>
void ParamRow<Record>::Set(Record& record, std::string_view text, const std::string& where) const {
    const ParamRef ref = field(record);
    const ParamType type = Type();
    bool ok = true;
    if (acceptsAuto && type == ParamType::Double && StringValue(text) == "auto") {
        *std::get<double*>(ref) = 0.0;
        return;
    }
    switch (type) {
        case ParamType::Double:
            if (const auto v = ParseNumber<double>(text)) {
                if (range && !range->Contains(*v))
                    throw UsageError(where, "must be " + range->Describe() + ", got '" +
                                                std::string(Trim(text)) + "'");
                *std::get<double*>(ref) = *v;
            } else {
                ok = false;
            }
            break;
        case ParamType::Int:
            if (const auto v = ParseNumber<int>(text))
                *std::get<int*>(ref) = *v;
            else
                ok = false;
            break;
        case ParamType::UInt32:
            if (const auto v = ParseNumber<uint32_t>(text))
                *std::get<uint32_t*>(ref) = *v;
            else
                ok = false;
            break;
        case ParamType::Bool:
            if (Trim(text) == "true" || Trim(text) == "false")
                *std::get<bool*>(ref) = Trim(text) == "true";
            else
                ok = false;
            break;
        case ParamType::String:
            *std::get<std::string*>(ref) = StringValue(text);
            break;
        case ParamType::Colour:
            if (const auto v = ParseColour(text))
                *std::get<std::array<float, 3>*>(ref) = *v;
            else
                ok = false;
            break;
        case ParamType::Choice:  // an unknown name throws, naming the known ones
            std::visit(
                [&](auto* f) {
                    using T = std::remove_pointer_t<decltype(f)>;
                    if constexpr (std::is_enum_v<T>)
                        *f = ParseChoice(EnumChoices<T>::names, StringValue(text), where,
                                         EnumChoices<T>::what);
                },
                ref);
            break;
    }
    if (!ok) {
        std::string expected = "expected " + std::string(TypeName(type));
        if (unit != "-") expected += " in " + std::string(unit);
        throw UsageError(where, expected + ", got '" + std::string(text) + "'");
    }
    if constexpr (std::is_same_v<Record, LayerSpec>)
        if (selectsTopKind) record.topKind = *topKind;
}

template <class Record>
bool ParamRow<Record>::UsedBy([[maybe_unused]] const Record& record) const {
    if constexpr (std::is_same_v<Record, LayerSpec>)
        return !topKind || record.topKind == *topKind;
    else
        return true;
}

template struct ParamRow<SceneConfig>;
template struct ParamRow<LayerSpec>;

std::span<const SceneParam> SceneParams() { return kSceneParams; }
std::span<const LayerParam> LayerParams() { return kLayerParams; }

const SceneParam* FindSceneParam(std::string_view key) {
    for (const SceneParam& p : kSceneParams)
        if (p.key == key) return &p;
    return nullptr;
}

const LayerParam* FindLayerParam(std::string_view key) {
    for (const LayerParam& p : kLayerParams)
        if (p.key == key) return &p;
    return nullptr;
}

namespace {
constexpr Choice<ParamType> kTypeNames[] = {
    {"a number", ParamType::Double},
    {"an integer", ParamType::Int},
    {"true or false", ParamType::Bool},
    {"a string", ParamType::String},
    {"an integer in [0, 4294967295]", ParamType::UInt32},
    {"a colour [r, g, b] with components in [0, 1]", ParamType::Colour},
    {"one of its names", ParamType::Choice}};
static_assert(std::size(kTypeNames) == size_t(ParamType::Choice) + 1, "a name for every type");
constexpr Choice<LayerTopKind> kTopKindKeys[] = {{"thickness", LayerTopKind::FromAbove},
                                                 {"top", LayerTopKind::Elevation},
                                                 {"top_raster", LayerTopKind::Raster}};
}  // namespace

std::string ValueRange::Describe() const {
    const bool below = lo > -1e308, above = hi < 1e308;
    if (below && above)
        return "in " + std::string(loOpen ? "(" : "[") + FormatDouble(lo) + ", " +
               FormatDouble(hi) + (hiOpen ? ")" : "]");
    if (below) return (loOpen ? "> " : ">= ") + FormatDouble(lo);
    if (above) return (hiOpen ? "< " : "<= ") + FormatDouble(hi);
    return "a number";
}

void CheckRanges(const SceneConfig& config) {
    for (const SceneParam& p : kSceneParams) {
        if (!p.range) continue;
        // The accessor serves reading and writing; reading leaves the record unchanged.
        const double v = *std::get<double*>(p.field(const_cast<SceneConfig&>(config)));
        if (!p.range->Contains(v))
            throw UsageError(std::string(p.key),
                             "must be " + p.range->Describe() + ", not " + FormatDouble(v));
    }
}

std::string_view TypeName(ParamType type) { return ChoiceName(kTypeNames, type, "a value"); }

std::string_view TopKindKey(LayerTopKind kind) {
    return ChoiceName(kTopKindKeys, kind, kTopKindKeys[0].name);
}

std::string FormatDouble(double value) { return ShortestText(value); }

std::string QuoteTomlString(std::string_view text) {
    std::string q = "\"";
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            q += '\\';
            q += ch;
        } else if (c == '\n') {
            q += "\\n";
        } else if (c == '\t') {
            q += "\\t";
        } else if (c < 0x20 || c == 0x7f) {
            char esc[8];
            std::snprintf(esc, sizeof esc, "\\u%04X", unsigned(c));
            q += esc;
        } else {
            q += ch;
        }
    }
    return q + "\"";
}

std::string FormatKeyHelp() { return SceneKeyHelp() + LayerKeyHelp(); }

std::string FormatParamTable(const SceneConfig& config) {
    constexpr size_t kValueWidth = 22;
    size_t keyWidth = 0;
    for (const SceneParam& p : kSceneParams) keyWidth = std::max(keyWidth, p.key.size());
    keyWidth += 2;
    const auto row = [&](std::string_view key, const std::string& value, const std::string& def,
                         std::string_view unit, std::string_view meaning) {
        return Pad(std::string(key), keyWidth) + Pad(Clip(value, kValueWidth), kValueWidth + 2) +
               Pad(Clip(def, kValueWidth), kValueWidth + 2) + Pad(std::string(unit), 9) +
               std::string(meaning) + "\n";
    };
    std::string text = row("key", "value", "default", "unit", "meaning");
    for (const SceneParam& p : kSceneParams)
        text += row(p.key, p.Get(config), p.Default(), p.unit, p.meaning);

    text += "\nlayers (top to bottom; the last is the bedrock):\n";
    size_t nameWidth = 4;
    for (const LayerSpec& l : config.layers) nameWidth = std::max(nameWidth, l.name.size());
    text += "  #  " + Pad("name", nameWidth + 2) + Pad("colour", 20) +
            Pad("activation_energy", 19) + Pad("erodible", 10) + "top\n";
    for (size_t i = 0; i < config.layers.size(); ++i) {
        const LayerSpec& l = config.layers[i];
        const char* energyUnit =
            config.sim.dissolutionModel == DissolutionModel::Paper ? " m^2/s" : " m^2/s^2";
        text += "  " + Pad(std::to_string(i), 3) + Pad(l.name, nameWidth + 2) +
                Pad(FindLayerParam("colour")->Get(l), 20) +
                Pad(FormatDouble(l.activationEnergy) + energyUnit, 19) +
                Pad(l.erodible ? "true" : "false", 10) + LayerTop(config.layers, i) + "\n";
    }
    if (config.layers.empty()) text += "  (none)\n";
    return text + "\n" + LayerKeyHelp();
}

}  // namespace strata
