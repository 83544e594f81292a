// Preset parsing (toml++), `--set` overrides, nearest-key suggestions and the effective config.
#include "src/params/preset_io.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>
#include <utility>

#include "src/common/choice.h"
#include "src/common/error.h"
#include "src/params/builtin_presets.h"
#include "src/params/param_table.h"

namespace strata {

namespace {

size_t EditDistance(std::string_view a, std::string_view b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 0; i < a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i + 1;
        for (size_t j = 0; j < b.size(); ++j) {
            const size_t above = row[j + 1];
            row[j + 1] = std::min({above + 1, row[j] + 1, diagonal + (a[i] != b[j] ? 1 : 0)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

/// The candidate closest to `word` by edit distance (first of equals).
std::string Nearest(std::string_view word, const std::vector<std::string>& candidates) {
    std::string best;
    size_t bestDistance = std::numeric_limits<size_t>::max();
    for (const std::string& c : candidates)
        if (const size_t d = EditDistance(word, c); d < bestDistance) {
            best = c;
            bestDistance = d;
        }
    return best;
}

/// " (did you mean 'KEY'?)" when a candidate is close enough to be a likely typo, else "".
std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates) {
    const std::string best = Nearest(word, candidates);
    if (best.empty() || EditDistance(word, best) > std::max<size_t>(3, word.size() / 2)) return "";
    return " (did you mean '" + best + "'?)";
}

std::vector<std::string> SceneKeys() {
    std::vector<std::string> keys;
    for (const SceneParam& p : SceneParams()) keys.emplace_back(p.key);
    keys.emplace_back("layers");
    return keys;
}

/// Layer keys with a prefix: "layers[2].thickness".
std::vector<std::string> LayerKeys(const std::string& prefix) {
    std::vector<std::string> keys;
    for (const LayerParam& p : LayerParams()) keys.push_back(prefix + "." + std::string(p.key));
    return keys;
}

std::string LayerKey(size_t i) { return "layers[" + std::to_string(i) + "]"; }

std::string Where(const std::string& source, const toml::source_region& region) {
    return source + ":" + std::to_string(region.begin.line);
}

constexpr Choice<toml::node_type> kNodeTypeNames[] = {
    {"a string", toml::node_type::string},
    {"an integer", toml::node_type::integer},
    {"a floating-point number", toml::node_type::floating_point},
    {"a boolean", toml::node_type::boolean},
    {"an array", toml::node_type::array},
    {"a table", toml::node_type::table}};

std::string_view NodeTypeName(const toml::node& node) {
    return ChoiceName(kNodeTypeNames, node.type(), "a date or time");
}

/// Assigns a TOML value to a field, checking its type (integers are accepted for doubles).
struct NodeAssigner {
    const toml::node& node;

    bool operator()(double* v) const {
        if (const auto* f = node.as_floating_point()) {
            if (!std::isfinite(f->get())) return false;
            *v = f->get();
        } else if (const auto* i = node.as_integer()) {
            *v = double(i->get());
        } else {
            return false;
        }
        return true;
    }
    bool operator()(int* v) const {
        const auto* i = node.as_integer();
        if (!i || i->get() < std::numeric_limits<int>::min() ||
            i->get() > std::numeric_limits<int>::max())
            return false;
        *v = int(i->get());
        return true;
    }
    bool operator()(uint32_t* v) const {
        const auto* i = node.as_integer();
        if (!i || i->get() < 0 || i->get() > std::numeric_limits<uint32_t>::max()) return false;
        *v = uint32_t(i->get());
        return true;
    }
    bool operator()(bool* v) const {
        const auto* b = node.as_boolean();
        if (b) *v = b->get();
        return b != nullptr;
    }
    bool operator()(std::string* v) const {
        const auto* s = node.as_string();
        if (s) *v = s->get();
        return s != nullptr;
    }
    bool operator()(std::array<float, 3>* v) const {
        const auto* a = node.as_array();
        if (!a || a->size() != 3) return false;
        std::array<float, 3> colour{};
        for (size_t i = 0; i < 3; ++i) {
            const std::optional<double> c = (*a)[i].value<double>();
            if (!c || !(*c >= 0.0 && *c <= 1.0)) return false;
            colour[i] = float(*c);
        }
        *v = colour;
        return true;
    }
    /// A choice's name: Assign parses it (ParamRow::Set, which names the known ones).
    template <class E>
    requires std::is_enum_v<E>
    bool operator()(E*) const { return false; }
};

template <class Record>
void Assign(const ParamRow<Record>& row, Record& record, const toml::node& node,
            const std::string& key, const std::string& source) {
    if (row.acceptsAuto && node.as_string() && node.as_string()->get() == "auto") {
        *std::get<double*>(row.field(record)) = 0.0;
        return;
    }
    if (row.Type() == ParamType::Choice && node.as_string()) {
        row.Set(record, QuoteTomlString(node.as_string()->get()), Where(source, node.source()));
        return;
    }
    if (std::visit(NodeAssigner{node}, row.field(record))) {
        if (row.range && !row.range->Contains(*std::get<double*>(row.field(record))))
            throw UsageError(Where(source, node.source()),
                             "'" + key + "' must be " + row.range->Describe() + ", not " +
                                 FormatDouble(*std::get<double*>(row.field(record))));
        return;
    }
    std::string expected = row.Type() == ParamType::Choice ? "one of " + row.Choices()
                                                           : std::string(TypeName(row.Type()));
    if (row.unit != "-") expected += " in " + std::string(row.unit);
    throw UsageError(Where(source, node.source()), "'" + key + "' must be " + expected + ", not " +
                                                       std::string(NodeTypeName(node)));
}

constexpr const char* kTopLayerHasTop =
    "the top layer reaches up to the terrain surface: it takes a thickness, not a top";

/// Reads one [[layers]] table; `thicknessGiven` tells whether it gives a thickness.
LayerSpec ReadLayer(const toml::table& table, size_t index, const std::string& source,
                    bool& thicknessGiven) {
    LayerSpec layer;
    layer.presetKey = LayerKey(index);
    std::vector<std::string> tops;
    std::vector<const LayerParam*> given;
    for (auto&& [k, node] : table) {
        const std::string key = layer.presetKey + "." + std::string(k.str());
        const LayerParam* p = FindLayerParam(k.str());
        if (!p)
            throw UsageError(
                Where(source, k.source()),
                "unknown layer key '" + key + "'" + DidYouMean(key, LayerKeys(layer.presetKey)));
        Assign(*p, layer, node, key, source);
        given.push_back(p);
        if (p->selectsTopKind) {
            tops.emplace_back(p->key);
            layer.topKind = *p->topKind;
        }
    }
    const std::string where = Where(source, table.source());
    if (tops.size() > 1)
        throw UsageError(where, layer.presetKey + " gives both " + tops[0] + " and " + tops[1] +
                                    ": give one of them");
    if (index == 0 && !tops.empty())
        throw UsageError(where, "layers[0]: " + std::string(kTopLayerHasTop));
    for (const LayerParam* p : given)
        if (!p->UsedBy(layer))
            throw UsageError(where, layer.presetKey + "." + std::string(p->key) +
                                        " applies only to a layer that gives " +
                                        std::string(TopKindKey(*p->topKind)));
    thicknessGiven =
        std::find(given.begin(), given.end(), FindLayerParam("thickness")) != given.end();
    return layer;
}

std::vector<LayerSpec> ReadLayers(const toml::node& node, const std::string& source) {
    const toml::array* array = node.as_array();
    if (!array)
        throw UsageError(Where(source, node.source()),
                         "'layers' must be an array of tables ([[layers]]), not " +
                             std::string(NodeTypeName(node)));
    std::vector<LayerSpec> layers;
    bool aboveGaveThickness = false;
    for (size_t i = 0; i < array->size(); ++i) {
        const toml::table* table = (*array)[i].as_table();
        if (!table)
            throw UsageError(Where(source, (*array)[i].source()),
                             LayerKey(i) + " must be a table ([[layers]])");
        bool thicknessGiven = false;
        layers.push_back(ReadLayer(*table, i, source, thicknessGiven));
        if (i > 0 && layers[i].topKind == LayerTopKind::FromAbove && !aboveGaveThickness) {
            const std::string why = LayerKey(i) + " gives no top, so it starts a thickness below " +
                                    LayerKey(i - 1) + ", which gives no thickness";
            throw UsageError(Where(source, table->source()), why + ": give one of them");
        }
        aboveGaveThickness = thicknessGiven;
    }
    return layers;
}

/// Whether `key` is a section of the scene keys ("terrain" for "terrain.size_x").
bool IsSection(std::string_view key) {
    for (const SceneParam& p : SceneParams())
        if (p.key.size() > key.size() && p.key.starts_with(key) && p.key[key.size()] == '.')
            return true;
    return false;
}

void ReadTable(const toml::table& table, const std::string& prefix, SceneConfig& config,
               const std::string& source) {
    for (auto&& [k, node] : table) {
        const std::string key =
            prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (key == "layers") {
            config.layers = ReadLayers(node, source);
        } else if (const SceneParam* p = FindSceneParam(key)) {
            Assign(*p, config, node, key, source);
        } else if (node.is_table() && IsSection(key)) {
            ReadTable(*node.as_table(), key, config, source);
        } else {
            throw UsageError(Where(source, k.source()),
                             "unknown preset key '" + key + "'" + DidYouMean(key, SceneKeys()));
        }
    }
}

/// Preset files are a few kB; anything past this is not one (and /dev/zero never ends).
constexpr std::uintmax_t kMaxPresetFileBytes = 1 << 20;

std::string ReadFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw Error(path, "cannot read the preset file: no such file");
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path, "cannot read the preset file: not a regular file");
    if (std::filesystem::file_size(path, ec) > kMaxPresetFileBytes)
        throw Error(path, "not a preset file: larger than 1 MiB");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot read the preset file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error(path, "cannot read the preset file");
    return text.str();
}

std::string BuiltinList() {
    std::string list;
    for (const std::string& n : BuiltinPresetNames()) list += (list.empty() ? "" : ", ") + n;
    return list;
}

/// "# [unit] meaning" ("# meaning" for dimensionless and text keys).
std::string CommentLine(std::string_view unit, std::string_view meaning) {
    std::string comment = "# ";
    if (unit != "-") comment.append("[").append(unit).append("] ");
    return comment.append(meaning);
}

std::string KeyLine(std::string_view key, const std::string& value, std::string_view unit,
                    std::string_view meaning) {
    std::string line = std::string(key) + " = " + value;
    if (line.size() < 34) line += std::string(34 - line.size(), ' ');
    return line + "  " + CommentLine(unit, meaning) + "\n";
}

}  // namespace

namespace {
/// How many `base` links a preset may follow: deeper is a cycle or a mistake.
constexpr int kMaxBaseDepth = 8;

/// Where a preset's text comes from: its name in messages, and whether it is a file on disk
/// (whose relative `base` paths are taken from its own folder) or a built-in.
struct PresetSource {
    std::string name;
    bool onDisk = false;
};

SceneConfig LoadPresetFollowingBases(const std::string& nameOrPath, int depth);

/// The configuration a preset starts from: its `base` preset (a built-in name or a path,
/// relative to the preset's own folder), already resolved, or the defaults.
SceneConfig BaseConfig(const toml::table& table, const PresetSource& source, int depth) {
    const toml::node* node = table.get("base");
    if (!node) return SceneConfig{};
    const auto* name = node->as_string();
    if (!name || name->get().empty())
        throw UsageError(
            Where(source.name, node->source()),
            "'base' must be the name or path of a preset, not " + std::string(NodeTypeName(*node)));
    if (depth >= kMaxBaseDepth)
        throw UsageError(Where(source.name, node->source()),
                         "'base' chain longer than " + std::to_string(kMaxBaseDepth) +
                             " presets (does a preset name itself as its base?)");
    std::string base = name->get();
    const std::filesystem::path basePath(base);
    if (source.onDisk && basePath.is_relative() &&
        (base.find('/') != std::string::npos || base.ends_with(".toml")))
        base = (std::filesystem::path(source.name).parent_path() / basePath).string();
    try {
        return LoadPresetFollowingBases(base, depth + 1);
    } catch (const UsageError& e) {
        throw UsageError(Where(source.name, node->source()),
                         "its base preset: " + std::string(e.what()));
    }
}

/// Parses preset text over its base configuration; `depth` counts the bases followed so far.
SceneConfig ParsePresetAt(std::string_view text, const PresetSource& source, int depth) {
    toml::table table;
    try {
        table = toml::parse(text, source.name);
    } catch (const toml::parse_error& e) {
        throw Error(Where(source.name, e.source()),
                    "TOML syntax error: " + std::string(e.description()));
    }
    SceneConfig config = BaseConfig(table, source, depth);
    table.erase("base");
    ReadTable(table, "", config, source.name);
    return config;
}

SceneConfig LoadPresetFollowingBases(const std::string& nameOrPath, int depth) {
    namespace fs = std::filesystem;
    const bool looksLikePath =
        nameOrPath.find('/') != std::string::npos || nameOrPath.ends_with(".toml");
    if (!looksLikePath) {
        for (const EmbeddedPreset& p : EmbeddedPresets())
            if (p.name == nameOrPath)
                return ParsePresetAt(p.text, {"presets/" + nameOrPath + ".toml", false}, depth);
        std::error_code ec;
        if (!fs::is_regular_file(nameOrPath, ec))
            throw UsageError(nameOrPath,
                             "unknown preset (built-in: " + BuiltinList() +
                                 "; nearest: " + Nearest(nameOrPath, BuiltinPresetNames()) + ")");
    }
    return ParsePresetAt(ReadFile(nameOrPath), {nameOrPath, true}, depth);
}
}  // namespace

SceneConfig ParsePreset(std::string_view text, const std::string& source) {
    return ParsePresetAt(text, {source, false}, 0);
}

SceneConfig LoadPreset(const std::string& nameOrPath) {
    return LoadPresetFollowingBases(nameOrPath, 0);
}

void ApplyOverride(SceneConfig& config, const std::string& keyEqualsValue) {
    const size_t eq = keyEqualsValue.find('=');
    if (eq == std::string::npos)
        throw UsageError("--set", "expected KEY=VALUE, got '" + keyEqualsValue + "'");
    std::string key = keyEqualsValue.substr(0, eq);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    const std::string_view value = std::string_view(keyEqualsValue).substr(eq + 1);

    if (!key.starts_with("layers[") && !key.starts_with("layers.")) {
        const SceneParam* p = FindSceneParam(key);
        if (!p)
            throw UsageError("--set",
                             "unknown preset key '" + key + "'" + DidYouMean(key, SceneKeys()));
        p->Set(config, value, "--set " + key);
        return;
    }

    // layers[I].KEY or layers.NAME.KEY
    const size_t dot = key.rfind('.');
    if (dot == std::string::npos || dot + 1 == key.size() || dot < 7)
        throw UsageError("--set", "expected layers[I].KEY or layers.NAME.KEY, got '" + key + "'");
    const std::string layerRef = key.substr(0, dot), layerKey = key.substr(dot + 1);
    size_t index = 0;
    if (key[6] == '[') {
        // "layers[" alone (from "layers[.KEY") would give from_chars a range that ends before
        // it begins: the digits lie between "layers[" and a closing ']'.
        if (layerRef.size() < 9 || layerRef.back() != ']')
            throw UsageError("--set", "bad layer index in '" + key + "'");
        const char* first = layerRef.data() + 7;
        const char* last = layerRef.data() + layerRef.size() - 1;
        const auto [end, ec] = std::from_chars(first, last, index);
        if (ec != std::errc() || end != last)
            throw UsageError("--set", "bad layer index in '" + key + "'");
        if (index >= config.layers.size())
            throw UsageError("--set", "no " + layerRef + ": the preset has " +
                                          std::to_string(config.layers.size()) + " layers");
    } else {
        const std::string name = layerRef.substr(7);
        std::vector<std::string> names;
        for (const LayerSpec& l : config.layers) names.push_back(l.name);
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end())
            throw UsageError("--set", "no layer named '" + name + "'" + DidYouMean(name, names));
        index = size_t(it - names.begin());
    }
    const LayerParam* p = FindLayerParam(layerKey);
    if (!p)
        throw UsageError("--set",
                         "unknown layer key '" + key + "'" + DidYouMean(key, LayerKeys(layerRef)));
    LayerSpec layer = config.layers[index];  // changed only when the override is valid
    p->Set(layer, value, "--set " + key);
    if (!p->UsedBy(layer))
        throw UsageError("--set " + key, "applies only to a layer that gives " +
                                             std::string(TopKindKey(*p->topKind)));
    if (index == 0 && layer.topKind != LayerTopKind::FromAbove)
        throw UsageError("--set " + key, kTopLayerHasTop);
    config.layers[index] = std::move(layer);
}

std::string WriteEffectiveConfig(const SceneConfig& config) {
    std::string text =
        "# strata effective configuration: every parameter with the value this run used.\n"
        "# Run it again with --preset FILE. Comments give [unit] and meaning.\n\n";
    std::string section;
    for (const SceneParam& p : SceneParams()) {
        const size_t dot = p.key.find('.');
        const std::string s =
            dot == std::string_view::npos ? "" : std::string(p.key.substr(0, dot));
        if (s != section) {
            text += "\n[" + s + "]\n";
            section = s;
        }
        text += KeyLine(p.key.substr(dot == std::string_view::npos ? 0 : dot + 1), p.Get(config),
                        p.unit, p.meaning);
    }
    text += "\n# Layers, top to bottom; the last is the non-erodible bedrock.\n";
    for (size_t i = 0; i < config.layers.size(); ++i) {
        const LayerSpec& layer = config.layers[i];
        const bool thicknessUsed =
            i + 1 < config.layers.size() && config.layers[i + 1].topKind == LayerTopKind::FromAbove;
        text += "\n[[layers]]\n";
        for (const LayerParam& p : LayerParams())
            if (p.UsedBy(layer))
                text += KeyLine(p.key, p.Get(layer), p.unit,
                                p.key == "thickness" && !thicknessUsed
                                    ? "unused: no layer below starts from this one's thickness"
                                    : p.meaning);
    }
    return text;
}

std::vector<std::string> BuiltinPresetNames() {
    std::vector<std::string> names;
    for (const EmbeddedPreset& p : EmbeddedPresets()) names.emplace_back(p.name);
    return names;
}

std::string BuiltinPresetText(const std::string& name) {
    for (const EmbeddedPreset& p : EmbeddedPresets())
        if (p.name == name) return std::string(p.text);
    throw UsageError(name, "unknown preset (built-in: " + BuiltinList() +
                               "; nearest: " + Nearest(name, BuiltinPresetNames()) + ")");
}

}  // namespace strata
