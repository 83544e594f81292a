// The parameter table covers every SceneConfig / LayerSpec field, and parses and prints values.
#include "src/params/param_table.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <set>
#include <type_traits>

#include "src/common/error.h"
#include "tests/common/expect_error.h"

namespace strata {
namespace {

/// Converts to any field type (unevaluated only): counts an aggregate's fields.
struct AnyField {
    template <class T>
    operator T() const;
};

template <class T, class... A>
constexpr size_t FieldCount() {
    if constexpr (requires { T{A{}..., AnyField{}}; })
        return FieldCount<T, A..., AnyField>();
    else
        return sizeof...(A);
}

/// Rows of a section ("water"), or of a key prefix ending in "_" ("water.river_").
size_t RowsIn(std::string_view section) {
    size_t n = 0;
    for (const SceneParam& p : SceneParams())
        if (p.key.starts_with(std::string(section) + (section.ends_with('_') ? "" : "."))) ++n;
    return n;
}

/// A valid value unlike the default, as Get would print it.
template <class Record>
std::string OtherValue(const ParamRow<Record>& p) {
    Record r;
    switch (p.Type()) {
        case ParamType::Double: {  // within the row's range: halfway to a bound above
            const double v = *std::get<double*>(p.field(r));
            if constexpr (std::is_same_v<Record, SceneConfig>)
                if (p.range && p.range->hi < 1e308) return FormatDouble(0.5 * (v + p.range->hi));
            return FormatDouble(v + 1.25);
        }
        case ParamType::Int:
            return std::to_string(*std::get<int*>(p.field(r)) + 2);
        case ParamType::UInt32:
            return std::to_string(*std::get<uint32_t*>(p.field(r)) + 12345);
        case ParamType::Bool:
            return *std::get<bool*>(p.field(r)) ? "false" : "true";
        case ParamType::String:
            return QuoteTomlString(std::string(p.key) + " \"quoted\" \\ \t");
        case ParamType::Colour:
            return "[0.25, 0.5, 0.75]";
        case ParamType::Choice: {  // the last name: the defaults are the first
            const std::string names = p.Choices();
            return QuoteTomlString(names.substr(names.rfind(", ") + 2));
        }
    }
    return "";
}

// A field added to SceneConfig, one of its sections or LayerSpec without a table row fails here.
TEST(ParamTable, CoversEveryField) {
    EXPECT_EQ(FieldCount<TerrainGenerator>(), RowsIn("terrain"));
    // water.river_* are RiverSettings' rows; + paths (ResolveRiver's)
    EXPECT_EQ(FieldCount<RiverSettings>(), RowsIn("water.river_") + 2);  // + maskSources
    // + lakeXY (ResolveLake's) + river (its own rows above)
    EXPECT_EQ(FieldCount<WaterSettings>(), RowsIn("water") - RowsIn("water.river_") + 2);
    EXPECT_EQ(FieldCount<ForceSettings>(), RowsIn("forces"));
    EXPECT_EQ(FieldCount<SimSettings>(), RowsIn("sim"));
    EXPECT_EQ(FieldCount<InputSettings>(), RowsIn("input"));
    size_t topLevel = 0;
    for (const SceneParam& p : SceneParams()) topLevel += p.key.find('.') == std::string::npos;
    // + the five sections and the layers array
    EXPECT_EQ(FieldCount<SceneConfig>(), topLevel + 5 + 1);
    // + topKind (given by top / top_raster) and presetKey (set by the reader)
    EXPECT_EQ(FieldCount<LayerSpec>(), LayerParams().size() + 2);
}

TEST(ParamTable, KeysAreUniqueSnakeCaseAndDocumented) {
    std::set<std::string_view> keys;
    std::set<std::string> sections;
    std::string lastSection;
    for (const SceneParam& p : SceneParams()) {
        EXPECT_TRUE(keys.insert(p.key).second) << p.key;
        EXPECT_EQ(p.key.find_first_not_of("abcdefghijklmnopqrstuvwxyz_.0123456789"),
                  std::string_view::npos)
            << p.key;
        EXPECT_FALSE(p.unit.empty()) << p.key;
        EXPECT_FALSE(p.meaning.empty()) << p.key;
        EXPECT_EQ(FindSceneParam(p.key), &p);
        // Top-level keys come first, each section in one run (the TOML writer relies on it).
        const size_t dot = p.key.find('.');
        const std::string section(dot == std::string_view::npos ? "" : p.key.substr(0, dot));
        if (section != lastSection) {
            EXPECT_FALSE(section.empty()) << p.key << ": top-level keys must come first";
            EXPECT_TRUE(sections.insert(section).second) << p.key << ": section split";
            lastSection = section;
        }
    }
    EXPECT_EQ(SceneParams().front().key, "name");
    for (const LayerParam& p : LayerParams()) {
        EXPECT_FALSE(p.unit.empty()) << p.key;
        EXPECT_FALSE(p.meaning.empty()) << p.key;
        EXPECT_EQ(FindLayerParam(p.key), &p);
    }
    EXPECT_EQ(FindSceneParam("water.levle"), nullptr);
}

TEST(ParamTable, DefaultsComeFromADefaultConfig) {
    EXPECT_EQ(FindSceneParam("water.level")->Default(), "4.0");
    EXPECT_EQ(FindSceneParam("sim.spacing")->Default(), "0.3");
    EXPECT_EQ(FindSceneParam("sim.epsilon")->Default(), "1e-05");
    EXPECT_EQ(FindSceneParam("seed")->Default(), "1");
    EXPECT_EQ(FindSceneParam("forces.periodic")->Default(), "false");
    EXPECT_EQ(FindSceneParam("terrain.generator")->Default(), "\"\"");
    EXPECT_EQ(FindLayerParam("colour")->Default(), "[0.6, 0.6, 0.6]");
    EXPECT_EQ(FindSceneParam("forces.wave_amplitude")->unit, "m/s^2");
    EXPECT_EQ(FindSceneParam("forces.wave_direction")->unit, "degrees");
}

// Every key, set through the table, reads back and changes its field and no other.
template <class Record>
void CheckSetGet(std::span<const ParamRow<Record>> rows) {
    for (const ParamRow<Record>& p : rows) {
        Record r;
        const std::string value = OtherValue(p);
        p.Set(r, value, std::string(p.key));
        EXPECT_EQ(p.Get(r), value) << p.key;
        EXPECT_NE(p.Get(r), p.Default()) << p.key;
        for (const ParamRow<Record>& q : rows) {
            if (&q != &p) {
                EXPECT_EQ(q.Get(r), q.Default()) << p.key << " changed " << q.key;
            }
        }
    }
}

TEST(ParamTable, EveryKeyRoundTripsThroughSetAndGet) {
    CheckSetGet(SceneParams());
    CheckSetGet(LayerParams());
}

TEST(ParamTable, ParsesTextForms) {
    SceneConfig c;
    FindSceneParam("water.level")->Set(c, " +2.5 ", "k");
    EXPECT_EQ(c.water.level, 2.5);
    FindSceneParam("water.level")->Set(c, "3", "k");
    EXPECT_EQ(c.water.level, 3.0);
    FindSceneParam("name")->Set(c, "my scene", "k");
    EXPECT_EQ(c.name, "my scene");
    FindSceneParam("name")->Set(c, "\"quoted \\\"x\\\"\"", "k");
    EXPECT_EQ(c.name, "quoted \"x\"");
    LayerSpec l;
    FindLayerParam("colour")->Set(l, "0.1,0.2, 0.3", "k");
    EXPECT_EQ(l.colour, (std::array<float, 3>{0.1f, 0.2f, 0.3f}));
    FindLayerParam("top")->Set(l, "5", "k");
    EXPECT_EQ(l.topKind, LayerTopKind::Elevation);
    EXPECT_EQ(l.topElevation, 5.0);
    FindLayerParam("top_raster")->Set(l, "tops.tif", "k");
    EXPECT_EQ(l.topKind, LayerTopKind::Raster);
    EXPECT_EQ(l.rasterPath, "tops.tif");
}

TEST(ParamTable, BadValuesNameKeyTypeAndUnit) {
    SceneConfig c;
    LayerSpec l;
    const auto message = [](auto&& f) {
        try {
            f();
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message([&] { FindSceneParam("water.level")->Set(c, "deep", "water.level"); }),
              "water.level: expected a number in m, got 'deep'");
    EXPECT_EQ(message([&] { FindSceneParam("input.band")->Set(c, "1.5", "input.band"); }),
              "input.band: expected an integer, got '1.5'");
    EXPECT_NE(message([&] { FindSceneParam("seed")->Set(c, "-1", "seed"); }), "no error");
    EXPECT_NE(message([&] { FindSceneParam("forces.periodic")->Set(c, "yes", "p"); }), "no error");
    EXPECT_NE(message([&] { FindSceneParam("sim.duration")->Set(c, "inf", "d"); }), "no error");
    EXPECT_NE(message([&] { FindSceneParam("sim.duration")->Set(c, "3s", "d"); }), "no error");
    EXPECT_NE(message([&] { FindLayerParam("colour")->Set(l, "[2, 0, 0]", "c"); }), "no error");
    EXPECT_NE(message([&] { FindLayerParam("colour")->Set(l, "0.1, 0.2", "c"); }), "no error");
    EXPECT_EQ(c.water.level, SceneConfig{}.water.level);
}

// The solver and the dissolution model are enums, parsed once, where the preset or --set gives
// them: by name, the bare or quoted word; another word names the known ones.
TEST(ParamTable, ChoicesParseToTheirEnumAndRefuseOtherNames) {
    SceneConfig c;
    const SceneParam& solver = *FindSceneParam("sim.solver");
    EXPECT_EQ(solver.Type(), ParamType::Choice);
    EXPECT_EQ(solver.Choices(), "wcsph, dfsph");
    EXPECT_EQ(FindSceneParam("sim.dissolution_model")->Choices(), "surface, paper");
    EXPECT_EQ(FindSceneParam("sim.spacing")->Choices(), "");
    EXPECT_EQ(solver.Default(), "\"wcsph\"");
    solver.Set(c, "dfsph", "k");
    EXPECT_EQ(c.sim.solver, PressureSolver::Dfsph);
    EXPECT_EQ(solver.Get(c), "\"dfsph\"");
    solver.Set(c, "\"wcsph\"", "k");
    EXPECT_EQ(c.sim.solver, PressureSolver::Wcsph);
    FindSceneParam("sim.dissolution_model")->Set(c, "paper", "k");
    EXPECT_EQ(c.sim.dissolutionModel, DissolutionModel::Paper);
    try {
        solver.Set(c, "sph", "--set sim.solver");
        ADD_FAILURE() << "no error for an unknown solver";
    } catch (const UsageError& e) {
        EXPECT_EQ(e.where(), "--set sim.solver");
        EXPECT_EQ(std::string(e.what()),
                  "--set sim.solver: unknown pressure solver 'sph' (known: wcsph, dfsph)");
    }
    EXPECT_EQ(c.sim.solver, PressureSolver::Wcsph);  // a refused name leaves the field
}

// Ranges live in the table: the parser refuses a value outside its row's, where it is given, and
// CheckRanges a configuration made in code; every default is within.
TEST(ParamTable, RangesRefuseValuesOutsideThem) {
    SceneConfig c;
    EXPECT_NO_THROW(CheckRanges(c));
    const SceneParam& cfl = *FindSceneParam("sim.cfl");
    ASSERT_TRUE(cfl.range);
    EXPECT_EQ(cfl.range->Describe(), "in (0.0, 1.0]");
    EXPECT_EQ(FindSceneParam("sim.dt_max")->range->Describe(), "> 0.0");
    EXPECT_EQ(FindSceneParam("sim.viscosity")->range->Describe(), ">= 0.0");
    cfl.Set(c, "1", "k");
    EXPECT_EQ(c.sim.cfl, 1.0);
    test::ExpectError([&] { cfl.Set(c, "1.5", "--set sim.cfl"); }, "--set sim.cfl",
                      "must be in (0.0, 1.0], got '1.5'");
    test::ExpectError([&] { cfl.Set(c, "0", "k"); }, "k", "must be in (0.0, 1.0]");
    EXPECT_EQ(c.sim.cfl, 1.0);  // a refused value leaves the field
    test::ExpectError([&] { FindSceneParam("sim.dt_max")->Set(c, "0", "k"); }, "k", "> 0.0");
    FindSceneParam("sim.viscosity")->Set(c, "0", "k");  // >= 0: inviscid is allowed
    EXPECT_EQ(c.sim.viscosity, 0.0);
    c.sim.rockDensity = -1.0;  // made in code, as the validations make theirs
    test::ExpectError([&] { CheckRanges(c); }, "sim.rock_density", "must be > 0.0, not -1.0");
    c.sim.rockDensity = std::nan("");
    EXPECT_THROW(CheckRanges(c), UsageError);
}

TEST(ParamTable, ParsingIgnoresTheLocale) {
    const std::string old = std::setlocale(LC_ALL, nullptr);
    if (!std::setlocale(LC_ALL, "de_DE.UTF-8") && !std::setlocale(LC_ALL, "fr_FR.UTF-8"))
        GTEST_SKIP() << "no comma-decimal locale installed";
    SceneConfig c;
    FindSceneParam("water.level")->Set(c, "2.5", "k");
    const std::string printed = FindSceneParam("water.level")->Get(c);
    std::setlocale(LC_ALL, old.c_str());
    EXPECT_EQ(c.water.level, 2.5);
    EXPECT_EQ(printed, "2.5");
}

TEST(ParamTable, FormatsValuesAsTomlLiterals) {
    EXPECT_EQ(FormatDouble(24.0), "24.0");
    EXPECT_EQ(FormatDouble(0.1), "0.1");
    EXPECT_EQ(FormatDouble(-2.0), "-2.0");
    EXPECT_EQ(FormatDouble(1e-5), "1e-05");
    EXPECT_EQ(FormatDouble(1e22), "1e+22");
    EXPECT_EQ(QuoteTomlString("a \"b\" \\ \n\x01"), "\"a \\\"b\\\" \\\\ \\n\\u0001\"");
}

TEST(ParamTable, TableListsValuesDefaultsUnitsAndLayers) {
    SceneConfig c;
    c.water.level = 2.5;
    c.layers.resize(2);
    c.layers[0].name = "sand";
    c.layers[1].name = "bedrock";
    c.layers[1].erodible = false;
    const std::string table = FormatParamTable(c);
    EXPECT_NE(table.find("water.level"), std::string::npos);
    EXPECT_NE(table.find("2.5"), std::string::npos);
    EXPECT_NE(table.find("m/s^2"), std::string::npos);
    EXPECT_NE(table.find("1.0 m below the top of sand"), std::string::npos);
    EXPECT_NE(table.find("activation_energy"), std::string::npos);
    EXPECT_NE(FormatKeyHelp().find("layers[I].KEY=VALUE"), std::string::npos);
}

}  // namespace
}  // namespace strata
