// The parameter table: every scalar SceneConfig and LayerSpec field with its preset key, unit and
// meaning, read and written as preset text (one table for the parser, --help, `presets show`).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "src/scene/scene_config.h"

namespace strata {

/// The value types of parameters, in the order of ParamRef's alternatives; Choice: any of the
/// enum alternatives after the colour, spelled as one of its names (cuda/config_choices.h).
enum class ParamType { Double, Int, Bool, String, UInt32, Colour, Choice };

/// A field of a record, by type.
using ParamRef = std::variant<double*, int*, bool*, std::string*, uint32_t*, std::array<float, 3>*,
                              PressureSolver*, DissolutionModel*>;

/// The values a number row takes: from lo to hi, each end excluded where it is open. NaN is in
/// no range.
struct ValueRange {
    double lo = -1e308, hi = 1e308;
    bool loOpen = false, hiOpen = false;

    bool Contains(double v) const {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    /// "> 0", ">= 0", "in (0, 1]".
    std::string Describe() const;
};
/// > 0 (a length, a time step, a density, a rate).
inline constexpr ValueRange kPositive{0.0, 1e308, true, false};
/// >= 0.
inline constexpr ValueRange kNonNegative{0.0, 1e308, false, false};

/// One row of a parameter table over records of type Record (SceneConfig or LayerSpec).
template <class Record>
struct ParamRow {
    std::string_view key;        ///< "water.level" (scene) or "activation_energy" (layer table)
    std::string_view unit;       ///< "m", "s", "m/s^2", "degrees", "-" (dimensionless or text)
    std::string_view meaning;    ///< one line, for --help and `strata presets show`
    ParamRef (*field)(Record&);  ///< the field this row reads and writes
    /// Layer rows: only layers whose top is of this kind use the key (none: every layer).
    std::optional<LayerTopKind> topKind = std::nullopt;
    /// Layer rows: giving the key makes the layer's top `topKind` (top, top_raster).
    bool selectsTopKind = false;
    /// Double rows: the value may be "auto", stored as 0 (the run chooses it).
    bool acceptsAuto = false;
    /// Double rows: the values it takes (none: any finite number). The parser refuses others,
    /// and CheckRanges refuses them in a record made in code.
    std::optional<ValueRange> range = std::nullopt;

    /// The value type of the field.
    ParamType Type() const;
    /// The field's value as a TOML literal: 4.0, 1e-05, 3, true, "text", [0.8, 0.7, 0.5].
    std::string Get(const Record& record) const;
    /// The value in a default-constructed record, as Get writes it.
    std::string Default() const { return Get(Record{}); }
    /// Parses `text` locale-independently (std::from_chars) into the field: a number, true|false,
    /// a string or a choice's name (bare or a TOML string literal), a colour "[r, g, b]" or
    /// "r,g,b". A bad value throws UsageError whose where() is `where`, naming the expected
    /// type and unit (a choice: the known names).
    void Set(Record& record, std::string_view text, const std::string& where) const;
    /// A Choice row's names, in order ("wcsph, dfsph"); "" for other rows.
    std::string Choices() const;
    /// Whether the record uses this key (layer geometry keys apply to one top kind).
    bool UsedBy(const Record& record) const;
};

using SceneParam = ParamRow<SceneConfig>;
using LayerParam = ParamRow<LayerSpec>;

/// Every scalar SceneConfig field, in preset-file order: top-level keys, then one section after
/// another (terrain, water, forces, sim, input). Keys are "section.snake_case_field".
std::span<const SceneParam> SceneParams();
/// The keys of one [[layers]] table, in preset-file order. A layer's top is the terrain surface
/// (layers[0]), its `top` or `top_raster`, or else lies the `thickness` of the layer above below
/// that layer's top (StrataModel::TopOf).
std::span<const LayerParam> LayerParams();

/// Refuses a value of `config` outside its row's range: strata::UsageError naming the key
/// ("sim.cfl: must be in (0, 1], not 2"), for configurations made in code (the parser refuses
/// them where a preset or --set gives them).
void CheckRanges(const SceneConfig& config);

/// The scene row with this key, or nullptr.
const SceneParam* FindSceneParam(std::string_view key);
/// The layer row with this key, or nullptr.
const LayerParam* FindLayerParam(std::string_view key);

/// "double", "integer", "true|false", "string", "unsigned 32-bit integer", "[r, g, b] in [0, 1]".
std::string_view TypeName(ParamType type);
/// A key's preset-file spelling of a layer top kind: "thickness", "top" or "top_raster".
std::string_view TopKindKey(LayerTopKind kind);

/// Shortest text that reads back to exactly `value`, with ".0" where it would look like an integer.
std::string FormatDouble(double value);
/// `text` as a TOML basic string literal (quoted and escaped).
std::string QuoteTomlString(std::string_view text);

/// Every scene and layer key with its default, unit and meaning (for --help).
std::string FormatKeyHelp();
/// Every scene key with its value in `config`, default, unit and meaning; the layers of `config`
/// (name, colour, activation energy, erodible, geometry); then FormatKeyHelp().
std::string FormatParamTable(const SceneConfig& config);

}  // namespace strata
