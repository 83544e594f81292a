// Presets: every built-in loads, overrides apply, errors name key, file and line, and the
// effective configuration reads back to the same SceneConfig.
#include "src/params/preset_io.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/common/error.h"
#include "src/params/param_table.h"
#include "tests/common/temp_dir.h"

namespace strata {
namespace {

/// Every table value of a config (and each layer's top kind and preset key), for comparisons.
std::vector<std::string> Values(const SceneConfig& c) {
    std::vector<std::string> v;
    for (const SceneParam& p : SceneParams()) v.push_back(std::string(p.key) + "=" + p.Get(c));
    for (const LayerSpec& l : c.layers) {
        for (const LayerParam& p : LayerParams()) v.push_back(std::string(p.key) + "=" + p.Get(l));
        v.push_back("kind=" + std::string(TopKindKey(l.topKind)));
        v.push_back("presetKey=" + l.presetKey);
    }
    return v;
}

/// The message of the UsageError `f` throws ("" when it throws none).
template <class F>
std::string UsageMessage(F&& f) {
    try {
        f();
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

std::string ReadFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

const std::vector<std::string> kExpectedPresets = {"canyon", "coastal-arch", "layered-mesa",
                                                   "river-bed", "sea-stacks"};

TEST(BuiltinPresets, AreTheEmbeddedPresetFiles) {
    const std::vector<std::string> names = BuiltinPresetNames();
    for (const std::string& n : kExpectedPresets)
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
    for (const std::string& n : names)
        EXPECT_EQ(BuiltinPresetText(n),
                  ReadFile(std::filesystem::path(STRATA_PRESETS_DIR) / (n + ".toml")))
            << n;
}

TEST(BuiltinPresets, EveryOneLoadsAndIsComplete) {
    for (const std::string& n : BuiltinPresetNames()) {
        SCOPED_TRACE(n);
        const SceneConfig c = LoadPreset(n);
        EXPECT_EQ(c.name, n);
        EXPECT_FALSE(c.description.empty());
        EXPECT_FALSE(c.terrain.kind.empty());
        EXPECT_TRUE(c.forces.waveAmplitude > 0.0 || c.forces.currentAcceleration > 0.0);
        ASSERT_GE(c.layers.size(), 3u);
        EXPECT_LE(c.layers.size(), 5u);
        for (size_t i = 0; i < c.layers.size(); ++i) {
            const LayerSpec& l = c.layers[i];
            EXPECT_EQ(l.presetKey, "layers[" + std::to_string(i) + "]");
            EXPECT_FALSE(l.name.empty());
            EXPECT_EQ(l.erodible, i + 1 < c.layers.size()) << l.name;
            EXPECT_GT(l.activationEnergy, 0.0) << l.name;
        }
    }
}

// The scale of the scenes this module ships (coastal-arch is tuned separately).
TEST(BuiltinPresets, ScenesHaveTheIntendedScale) {
    for (const std::string n : {"canyon", "layered-mesa", "river-bed", "sea-stacks"}) {
        SCOPED_TRACE(n);
        const SceneConfig c = LoadPreset(n);
        EXPECT_NEAR(c.sim.spacing, 0.3, 0.05);
        EXPECT_NEAR(c.terrain.sizeX, 24.0, 4.0);
        EXPECT_NEAR(c.terrain.sizeY, 16.0, 4.0);
        EXPECT_GE(c.sim.duration, 20.0);
        EXPECT_LE(c.sim.duration, 40.0);
        double softest = 1e30, hardest = 0.0;
        for (const LayerSpec& l : c.layers)
            if (l.erodible) {
                softest = std::min(softest, l.activationEnergy);
                hardest = std::max(hardest, l.activationEnergy);
            }
        // Surface-model hardness (J/kg) against water at e = 1/2 u^2 ~ 0.5-2 at these scales:
        // soft beds go, hard beds stand out (exp(-E0 / e) orders of magnitude apart).
        EXPECT_GE(softest, 0.1);
        EXPECT_LE(hardest, 50.0);
        EXPECT_GE(hardest / softest, 5.0);
    }
    const SceneConfig river = LoadPreset("river-bed");
    EXPECT_EQ(river.terrain.kind, "river-bed");
    EXPECT_GT(river.forces.currentAcceleration, 0.0);
    EXPECT_TRUE(river.forces.periodic);
    EXPECT_EQ(LoadPreset("sea-stacks").terrain.kind, "sea-stacks");
    EXPECT_EQ(LoadPreset("layered-mesa").terrain.kind, "mesa");
    EXPECT_EQ(LoadPreset("canyon").terrain.kind, "canyon");
}

TEST(BuiltinPresets, UnknownNameListsBuiltinsAndTheNearest) {
    const std::string m = UsageMessage([] { LoadPreset("coastal-arc"); });
    EXPECT_NE(m.find("unknown preset"), std::string::npos) << m;
    EXPECT_NE(m.find("river-bed"), std::string::npos) << m;
    EXPECT_NE(m.find("nearest: coastal-arch"), std::string::npos) << m;
    EXPECT_NE(UsageMessage([] { BuiltinPresetText("nope"); }), "");
}

TEST(EffectiveConfig, EveryBuiltinRoundTrips) {
    for (const std::string& n : BuiltinPresetNames()) {
        SCOPED_TRACE(n);
        const SceneConfig a = LoadPreset(n);
        const std::string text = WriteEffectiveConfig(a);
        const SceneConfig b = ParsePreset(text, "effective.toml");
        EXPECT_EQ(Values(a), Values(b));
        EXPECT_EQ(WriteEffectiveConfig(b), text);
    }
}

TEST(EffectiveConfig, NonDefaultValuesRoundTrip) {
    SceneConfig a;
    a.name = "odd \"name\" \\ with\ttab";
    a.description = "x = [1, 2] # not a comment";
    a.seed = 4000000000u;
    a.terrain.kind = "mesa";
    a.water.level = 0.1 + 0.2;  // not a short decimal
    a.sim.epsilon = 3e-7;
    a.sim.dissolution = false;
    a.sim.solver = PressureSolver::Dfsph;
    a.sim.dissolutionModel = DissolutionModel::Paper;
    a.forces.periodic = true;
    a.input.band = 3;
    a.input.verticalMax = -1234.5;
    a.layers.resize(4);
    a.layers[0].name = "sand";
    a.layers[0].colour = {0.1f, 1.0f / 3.0f, 0.0f};
    a.layers[0].thickness = 0.7;
    a.layers[0].noiseAmplitude = 0.25;
    a.layers[1].name = "tilted";
    a.layers[1].topKind = LayerTopKind::Elevation;
    a.layers[1].topElevation = -2.0;
    a.layers[1].dipDegrees = 12.5;
    a.layers[1].dipDirectionDegrees = 270.0;
    a.layers[1].thickness = 2.5;  // unused: the next layer gives its own top
    a.layers[2].name = "from raster";
    a.layers[2].topKind = LayerTopKind::Raster;
    a.layers[2].rasterPath = "tops/layer 2.tif";
    a.layers[2].thickness = 1.5;  // the bedrock follows it
    a.layers[3].name = "bedrock";
    a.layers[3].erodible = false;
    for (size_t i = 0; i < a.layers.size(); ++i)
        a.layers[i].presetKey = "layers[" + std::to_string(i) + "]";
    const std::string text = WriteEffectiveConfig(a);
    const SceneConfig b = ParsePreset(text, "effective.toml");
    EXPECT_EQ(Values(a), Values(b)) << text;
    EXPECT_EQ(b.water.level, a.water.level);
    EXPECT_EQ(b.layers[0].colour, a.layers[0].colour);
    EXPECT_NE(text.find("# [m/s^2]"), std::string::npos);
    EXPECT_NE(text.find("unused"), std::string::npos);  // layers[1].thickness
}

TEST(EffectiveConfig, AutoSpacingRoundTripsAsTheWordAuto) {
    SceneConfig a = LoadPreset("coastal-arch");
    ApplyOverride(a, "sim.spacing=auto");
    EXPECT_EQ(a.sim.spacing, 0.0);
    const std::string text = WriteEffectiveConfig(a);
    EXPECT_NE(text.find("spacing = \"auto\""), std::string::npos) << text;
    EXPECT_EQ(ParsePreset(text, "effective.toml").sim.spacing, 0.0);
    ApplyOverride(a, "sim.spacing=0.25");
    EXPECT_EQ(a.sim.spacing, 0.25);
    // Only sim.spacing takes "auto".
    EXPECT_THROW(ApplyOverride(a, "water.level=auto"), UsageError);
}

TEST(Override, SetsSceneAndLayerKeys) {
    SceneConfig c = LoadPreset("coastal-arch");
    ApplyOverride(c, "water.level=3.5");
    EXPECT_EQ(c.water.level, 3.5);
    ApplyOverride(c, "forces.periodic=true");
    EXPECT_TRUE(c.forces.periodic);
    ApplyOverride(c, "name=my arch");
    EXPECT_EQ(c.name, "my arch");
    ApplyOverride(c, "layers[1].activation_energy=0.3");
    EXPECT_EQ(c.layers[1].activationEnergy, 0.3);
    ApplyOverride(c, "layers.limestone.activation_energy=1.75");
    EXPECT_EQ(c.layers[2].activationEnergy, 1.75);
    ApplyOverride(c, "layers[0].colour=0.1,0.2,0.3");
    EXPECT_EQ(c.layers[0].colour, (std::array<float, 3>{0.1f, 0.2f, 0.3f}));
    ApplyOverride(c, "layers[1].top=4.5");
    EXPECT_EQ(c.layers[1].topElevation, 4.5);
}

TEST(Override, UnknownKeySuggestsTheNearest) {
    SceneConfig c = LoadPreset("coastal-arch");
    EXPECT_EQ(UsageMessage([&] { ApplyOverride(c, "water.levle=3"); }),
              "--set: unknown preset key 'water.levle' (did you mean 'water.level'?)");
    EXPECT_NE(UsageMessage([&] {
                  ApplyOverride(c, "layers[1].activation_enrgy=1");
              }).find("did you mean 'layers[1].activation_energy'?"),
              std::string::npos);
    EXPECT_NE(UsageMessage([&] {
                  ApplyOverride(c, "layers.limestne.erodible=false");
              }).find("did you mean 'limestone'?"),
              std::string::npos);
    EXPECT_NE(UsageMessage([&] { ApplyOverride(c, "layers[9].name=x"); }).find("4 layers"),
              std::string::npos);
    EXPECT_NE(UsageMessage([&] { ApplyOverride(c, "water.level"); }).find("KEY=VALUE"),
              std::string::npos);
    EXPECT_EQ(UsageMessage([&] { ApplyOverride(c, "zzzzzzzzzzzzzzzzzz.q=1"); }),
              "--set: unknown preset key 'zzzzzzzzzzzzzzzzzz.q'");
}

TEST(Override, BadValuesNameTheKeyAndType) {
    SceneConfig c = LoadPreset("coastal-arch");
    EXPECT_EQ(UsageMessage([&] { ApplyOverride(c, "water.level=deep"); }),
              "--set water.level: expected a number in m, got 'deep'");
    EXPECT_NE(
        UsageMessage([&] { ApplyOverride(c, "layers[0].erodible=maybe"); }).find("true or false"),
        std::string::npos);
    EXPECT_NE(UsageMessage([&] { ApplyOverride(c, "layers[0].top=3"); }).find("thickness"),
              std::string::npos);
    EXPECT_NE(UsageMessage([&] { ApplyOverride(c, "layers[0].dip=3"); }).find("gives top"),
              std::string::npos);
    // A rejected override leaves the configuration as it was.
    EXPECT_EQ(WriteEffectiveConfig(c), WriteEffectiveConfig(LoadPreset("coastal-arch")));
}

TEST(Override, MalformedLayerIndexIsAUsageError) {
    SceneConfig c = LoadPreset("coastal-arch");
    for (const char* bad : {"layers[.top=1", "layers[].top=1", "layers[1.top=1", "layers[x].top=1",
                            "layers[-1].top=1", "layers[ 1].top=1"}) {
        EXPECT_EQ(
            UsageMessage([&] { ApplyOverride(c, bad); }),
            "--set: bad layer index in '" + std::string(bad).substr(0, std::strlen(bad) - 2) + "'")
            << bad;
    }
    ApplyOverride(c, "layers[1].thickness=2.5");
    EXPECT_EQ(c.layers[1].thickness, 2.5);
}

TEST(PresetFile, UnknownKeyNamesFileLineAndNearestKey) {
    EXPECT_EQ(UsageMessage([] { ParsePreset("name = \"x\"\n[water]\nlevle = 3\n", "my.toml"); }),
              "my.toml:3: unknown preset key 'water.levle' (did you mean 'water.level'?)");
    EXPECT_EQ(
        UsageMessage([] { ParsePreset("[[layers]]\nname = \"a\"\nthicknes = 1\n", "l.toml"); }),
        "l.toml:3: unknown layer key 'layers[0].thicknes' (did you mean "
        "'layers[0].thickness'?)");
    EXPECT_NE(UsageMessage([] { ParsePreset("[terrain.sub]\nx = 1\n", "t.toml"); }), "");
}

TEST(PresetFile, WrongTypesNameFileLineKeyAndType) {
    EXPECT_EQ(UsageMessage([] { ParsePreset("\n[water]\nlevel = \"high\"\n", "w.toml"); }),
              "w.toml:3: 'water.level' must be a number in m, not a string");
    EXPECT_NE(UsageMessage([] { ParsePreset("seed = -1\n", "s.toml"); }).find("s.toml:1"),
              std::string::npos);
    EXPECT_NE(UsageMessage([] { ParsePreset("[input]\nband = 1.0\n", "b.toml"); }).find("integer"),
              std::string::npos);
    EXPECT_NE(UsageMessage([] {
                  ParsePreset("[[layers]]\ncolour = [0.5, 0.5]\n", "c.toml");
              }).find("c.toml:2: 'layers[0].colour' must be a colour"),
              std::string::npos);
    EXPECT_NE(UsageMessage([] { ParsePreset("layers = 3\n", "a.toml"); }).find("array of tables"),
              std::string::npos);
    // Integers are fine for doubles.
    EXPECT_EQ(ParsePreset("[water]\nlevel = 3\n", "i.toml").water.level, 3.0);
    // A number outside its row's range is refused at its line.
    EXPECT_EQ(UsageMessage([] { ParsePreset("[sim]\ncfl = 1.5\n", "r.toml"); }),
              "r.toml:2: 'sim.cfl' must be in (0.0, 1.0], not 1.5");
    // A choice is one of its names, refused where the file gives another.
    EXPECT_EQ(ParsePreset("[sim]\nsolver = \"dfsph\"\n", "d.toml").sim.solver,
              PressureSolver::Dfsph);
    EXPECT_EQ(UsageMessage([] { ParsePreset("[sim]\n\nsolver = \"sph\"\n", "u.toml"); }),
              "u.toml:3: unknown pressure solver 'sph' (known: wcsph, dfsph)");
    EXPECT_EQ(UsageMessage([] { ParsePreset("[sim]\ndissolution_model = 2\n", "m.toml"); }),
              "m.toml:2: 'sim.dissolution_model' must be one of surface, paper, not an integer");
}

TEST(PresetFile, SyntaxErrorNamesFileAndLine) {
    try {
        ParsePreset("name = \"a\"\n\n[water\nlevel = 3\n", "broken.toml");
        FAIL() << "no error";
    } catch (const UsageError&) {
        FAIL() << "a syntax error is not a usage error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), "broken.toml:3");
        EXPECT_NE(std::string(e.what()).find("TOML syntax error"), std::string::npos);
    }
}

// toml++ 3.3.0 reached __builtin_unreachable() on these (found by fuzz_preset; CMakeLists.txt
// builds with the fixed header). Without a sanitizer the old code happened to work, so the
// sanitizer build (scripts/sanitize.sh) is what fails on a regression; these check the results.
TEST(PresetFile, NonAsciiCharactersToml330MishandledParseOrFailCleanly) {
    EXPECT_EQ(ParsePreset("name = \"\"\"\\\n\xc2\xa7 \xd2\x8c\"\"\"\n", "u.toml").name,
              "\xc2\xa7 \xd2\x8c");
    for (const char* text : {"\xcc\xaa", "name = 1\xe3\x80\x81\n", "\xef\xb9\x90 = 2"}) {
        try {
            ParsePreset(text, "u.toml");
            ADD_FAILURE() << "no error for " << text;
        } catch (const Error& e) {
            EXPECT_EQ(e.where(), "u.toml:1") << e.what();
            EXPECT_NE(std::string(e.what()).find("TOML syntax error"), std::string::npos);
        }
    }
}

TEST(PresetFile, LayerGeometryRules) {
    const std::string twoTops =
        "[[layers]]\nthickness = 1\n[[layers]]\ntop = 1\ntop_raster = \"x.tif\"\n";
    EXPECT_NE(UsageMessage([&] { ParsePreset(twoTops, "g.toml"); }).find("g.toml:3"),
              std::string::npos);
    EXPECT_NE(UsageMessage([] {
                  ParsePreset("[[layers]]\ntop = 1\n", "g.toml");
              }).find("terrain surface"),
              std::string::npos);
    // layers[2] follows layers[1], which gives no thickness.
    const std::string noThickness =
        "[[layers]]\n[[layers]]\ntop = 3\n[[layers]]\nerodible = false\n";
    EXPECT_NE(UsageMessage([&] { ParsePreset(noThickness, "g.toml"); }).find("g.toml:4: layers[2]"),
              std::string::npos);
    EXPECT_NE(UsageMessage([] {
                  ParsePreset("[[layers]]\nthickness = 1\ndip = 3\n", "g.toml");
              }).find("layers[0].dip applies only to a layer that gives top"),
              std::string::npos);
    const SceneConfig c = ParsePreset(
        "[[layers]]\n[[layers]]\ntop = 3\ndip = 4\nthickness = 1\n[[layers]]\nerodible = false\n",
        "g.toml");
    ASSERT_EQ(c.layers.size(), 3u);
    EXPECT_EQ(c.layers[1].topKind, LayerTopKind::Elevation);
    EXPECT_EQ(c.layers[1].dipDegrees, 4.0);
    EXPECT_EQ(c.layers[2].topKind, LayerTopKind::FromAbove);
}

TEST(PresetFile, LoadsFromAPathAndReportsAMissingFile) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "strata_params_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "mine.toml").string();
    std::ofstream(path) << "name = \"mine\"\n[sim]\nspacing = 0.25\n";
    const SceneConfig c = LoadPreset(path);
    EXPECT_EQ(c.name, "mine");
    EXPECT_EQ(c.sim.spacing, 0.25);
    std::filesystem::remove_all(dir);
    try {
        LoadPreset("no/such/preset.toml");
        FAIL() << "no error";
    } catch (const UsageError&) {
        FAIL() << "a missing file is a failure, not a usage error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), "no/such/preset.toml");
    }
}

TEST(PresetBase, InheritsEveryKeyAndOverridesWhatTheFileSets) {
    const test::TempDir dir;
    std::ofstream(dir.File("mine.toml")) << "base = \"coastal-arch\"\nname = \"mine\"\n"
                                         << "[sim]\nspacing = 0.2\n";
    const SceneConfig base = LoadPreset("coastal-arch");
    const SceneConfig mine = LoadPreset(dir.File("mine.toml"));
    EXPECT_EQ(mine.name, "mine");
    EXPECT_EQ(mine.sim.spacing, 0.2);
    SceneConfig expected = base;
    expected.name = "mine";
    expected.sim.spacing = 0.2;
    EXPECT_EQ(Values(mine), Values(expected));
}

TEST(PresetBase, LayersReplaceTheBasesColumnWhole) {
    const SceneConfig c = ParsePreset(
        "base = \"coastal-arch\"\n[[layers]]\nname = \"granite\"\nactivation_energy = 50.0\n",
        "mine.toml");
    ASSERT_EQ(c.layers.size(), 1u);
    EXPECT_EQ(c.layers[0].name, "granite");
    EXPECT_EQ(c.water.level, LoadPreset("coastal-arch").water.level);
}

TEST(PresetBase, ChainsThroughRelativePathsFromTheFilesOwnFolder) {
    const test::TempDir dir;
    std::filesystem::create_directories(dir.File("sub"));
    std::ofstream(dir.File("sub/a.toml")) << "base = \"river-bed\"\n[water]\nlevel = 2.0\n";
    std::ofstream(dir.File("b.toml")) << "base = \"sub/a.toml\"\n[sim]\nduration = 5.0\n";
    const SceneConfig b = LoadPreset(dir.File("b.toml"));
    EXPECT_EQ(b.water.level, 2.0);
    EXPECT_EQ(b.sim.duration, 5.0);
    EXPECT_EQ(b.layers.size(), LoadPreset("river-bed").layers.size());
}

TEST(PresetBase, BadBasesNameTheFileAndLine) {
    const std::string unknown =
        UsageMessage([] { ParsePreset("\nbase = \"coastal-arc\"\n", "mine.toml"); });
    EXPECT_NE(unknown.find("mine.toml:2"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("coastal-arch"), std::string::npos) << unknown;  // the nearest
    const std::string notText = UsageMessage([] { ParsePreset("base = 3\n", "mine.toml"); });
    EXPECT_NE(notText.find("'base' must be the name or path of a preset"), std::string::npos)
        << notText;
    const test::TempDir dir;
    std::ofstream(dir.File("loop.toml")) << "base = \"loop.toml\"\n";
    const std::string loop = UsageMessage([&] { LoadPreset(dir.File("loop.toml")); });
    EXPECT_NE(loop.find("chain longer than 8"), std::string::npos) << loop;
    EXPECT_NE(UsageMessage([] {
                  ParsePreset("[sim]\nbase = \"canyon\"\n", "m.toml");
              }).find("unknown preset key 'sim.base'"),
              std::string::npos);
}

}  // namespace
}  // namespace strata
