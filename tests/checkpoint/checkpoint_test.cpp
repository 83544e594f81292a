// Checkpoints of the core: a simulation saved between two steps and restored into a fresh one
// goes on bit for bit as the uninterrupted run; the file format round-trips and refuses
// truncated, corrupt, foreign and malformed files by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <regex>

#include "src/checkpoint/checkpoint_file.h"
#include "src/common/checksum.h"
#include "src/common/error.h"
#include "src/scene/lattice.h"
#include "tests/core/small_scene.h"

namespace strata {
namespace {

namespace fs = std::filesystem;

using test::SmallScene;

/// Runs `call`, expecting a strata::Error whose message contains `part`.
template <class Call>
void ExpectErrorContains(Call call, const std::string& part) {
    try {
        call();
        ADD_FAILURE() << "no error (expected one saying '" << part << "')";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

template <class T>
bool BitwiseEqual(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// Both runs' particles and statistics, bit for bit.
void ExpectSameRun(const Simulation& a, const Simulation& b) {
    const HostParticles pa = a.Snapshot(), pb = b.Snapshot();
    EXPECT_TRUE(BitwiseEqual(pa.pos, pb.pos));
    EXPECT_TRUE(BitwiseEqual(pa.vel, pb.vel));
    EXPECT_TRUE(BitwiseEqual(pa.energy, pb.energy));
    EXPECT_TRUE(BitwiseEqual(pa.dissolvedAt, pb.dissolvedAt));
    EXPECT_TRUE(BitwiseEqual(pa.density, pb.density));
    EXPECT_TRUE(BitwiseEqual(pa.pressure, pb.pressure));
    EXPECT_EQ(a.stats().steps, b.stats().steps);
    EXPECT_EQ(std::memcmp(&a.stats().time, &b.stats().time, sizeof(double)), 0);
    EXPECT_EQ(a.stats().dtMin, b.stats().dtMin);
    EXPECT_EQ(a.stats().densityIterations, b.stats().densityIterations);
}

struct Case {
    Backend backend;
    PressureSolver solver;
};

class CheckpointResume : public ::testing::TestWithParam<Case> {
  protected:
    void SetUp() override {
        if (GetParam().backend == Backend::Cuda && !CudaUsable())
            GTEST_SKIP() << "no usable CUDA device: GPU resume not checked here";
    }
};

INSTANTIATE_TEST_SUITE_P(Backends, CheckpointResume,
                         ::testing::Values(Case{Backend::Cpu, PressureSolver::Wcsph},
                                           Case{Backend::Cpu, PressureSolver::Dfsph},
                                           Case{Backend::Cuda, PressureSolver::Wcsph},
                                           Case{Backend::Cuda, PressureSolver::Dfsph}),
                         [](const auto& info) {
                             return std::string(BackendName(info.param.backend)) + "_" +
                                    PressureSolverName(info.param.solver);
                         });

TEST_P(CheckpointResume, RestoredRunGoesOnBitForBit) {
    HostParticles p;
    const SimulationConfig c = SmallScene(GetParam().backend, GetParam().solver, p);
    // DFSPH's steps are ~10 neighbour passes each and several times longer: fewer of them
    // reach as far into the dissolution.
    const int steps = GetParam().solver == PressureSolver::Dfsph ? 40 : 200, saved = steps * 3 / 5;
    Simulation whole(c, p);
    for (int i = 0; i < steps; ++i) whole.Step();

    Simulation first(c, p);
    for (int i = 0; i < saved; ++i) first.Step();
    // Through the file format, as a resumed run gets it.
    Checkpoint checkpoint;
    checkpoint.state = first.SaveState();
    const Checkpoint loaded = DecodeCheckpoint(EncodeCheckpoint(checkpoint), "test");
    Simulation resumed(c, p);
    resumed.RestoreState(loaded.state);
    for (int i = saved; i < steps; ++i) resumed.Step();

    ExpectSameRun(whole, resumed);
    size_t dissolved = 0;
    for (float t : whole.Snapshot().dissolvedAt) dissolved += t >= 0.0f;
    EXPECT_GT(dissolved, 0u) << "the run should have dissolved rock before its end";
}

// Why the arrays are saved in the engine's cell order: restored in creation order (what
// Snapshot hands out), the next stable sort orders each cell differently, neighbour sums add in
// another order, and the run parts from the uninterrupted one.
TEST(CheckpointOrder, CreationOrderWouldPartFromTheRun) {
    HostParticles p;
    const SimulationConfig c = SmallScene(Backend::Cpu, PressureSolver::Wcsph, p);
    Simulation whole(c, p);
    for (int i = 0; i < 60; ++i) whole.Step();
    Simulation first(c, p);
    for (int i = 0; i < 40; ++i) first.Step();
    SimulationState state = first.SaveState();
    EngineState& e = state.engine;
    std::vector<size_t> order(e.id.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return e.id[a] < e.id[b]; });
    auto byId = [&](auto& v) {
        auto copy = v;
        for (size_t i = 0; i < order.size(); ++i) v[i] = copy[order[i]];
    };
    byId(e.pos), byId(e.vel), byId(e.rhoP), byId(e.solidField), byId(e.energy);
    byId(e.activation), byId(e.dissolvedAt), byId(e.layer), byId(e.id);
    Simulation resumed(c, p);
    resumed.RestoreState(state);
    for (int i = 40; i < 60; ++i) resumed.Step();
    EXPECT_FALSE(BitwiseEqual(whole.Snapshot().pos, resumed.Snapshot().pos));
}

/// A checkpoint of the small scene after a few steps.
Checkpoint SmallCheckpoint() {
    HostParticles p;
    const SimulationConfig c = SmallScene(Backend::Cpu, PressureSolver::Dfsph, p);
    Simulation sim(c, p);
    for (int i = 0; i < 5; ++i) sim.Step();
    Checkpoint ck;
    ck.meta = {{"config", "[sim]\nspacing = 0.05\n"}, {"empty", ""}};
    ck.state = sim.SaveState();
    return ck;
}

TEST(CheckpointFormat, RoundTripsEveryField) {
    const Checkpoint a = SmallCheckpoint();
    const std::string bytes = EncodeCheckpoint(a);
    const Checkpoint b = DecodeCheckpoint(bytes, "ck");
    EXPECT_EQ(b.strataVersion, StrataVersion());
    EXPECT_EQ(b.meta, a.meta);
    EXPECT_EQ(b.Meta("config"), "[sim]\nspacing = 0.05\n");
    EXPECT_EQ(b.Meta("absent"), "");
    EXPECT_EQ(b.state.stats.steps, 5);
    const TimeStepStats &s = a.state.stats, &t = b.state.stats;
    EXPECT_TRUE(
        s.time == t.time && s.dtMin == t.dtMin && s.dtMax == t.dtMax && s.lastDt == t.lastDt &&
        s.maxSpeed == t.maxSpeed && s.densityIterations == t.densityIterations &&
        s.divergenceIterations == t.divergenceIterations &&
        s.maxDensityIterations == t.maxDensityIterations &&
        s.unconvergedSolves == t.unconvergedSolves && s.clampedAtDomain == t.clampedAtDomain);
    EXPECT_GT(t.densityIterations, 0) << "DFSPH's solver statistics travel too";
    EXPECT_EQ(a.state.solidChanged, b.state.solidChanged);
    const EngineState &x = a.state.engine, &y = b.state.engine;
    EXPECT_FALSE(x.kSum.empty()) << "DFSPH keeps its warm start";
    EXPECT_TRUE(BitwiseEqual(x.pos, y.pos) && BitwiseEqual(x.vel, y.vel) &&
                BitwiseEqual(x.rhoP, y.rhoP) && BitwiseEqual(x.solidField, y.solidField) &&
                BitwiseEqual(x.kSum, y.kSum) && BitwiseEqual(x.energy, y.energy) &&
                BitwiseEqual(x.activation, y.activation) &&
                BitwiseEqual(x.dissolvedAt, y.dissolvedAt) && BitwiseEqual(x.layer, y.layer) &&
                BitwiseEqual(x.id, y.id));
    EXPECT_EQ(x.lastDt, y.lastDt);
    EXPECT_EQ(EncodeCheckpoint(b), bytes) << "encoding is a function of the content";
}

TEST(CheckpointFormat, EveryTruncationIsRefused) {
    const std::string bytes = EncodeCheckpoint(SmallCheckpoint());
    // Every cut inside the header and the first kilobyte, then a stride through the arrays.
    for (size_t n = 0; n < bytes.size(); n += (n < 1024 ? 1 : 997)) {
        try {
            DecodeCheckpoint(std::string_view(bytes).substr(0, n), "cut.ck");
            ADD_FAILURE() << "a checkpoint cut to " << n << " of " << bytes.size()
                          << " bytes was read";
        } catch (const Error& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind("cut.ck: ", 0), 0u) << what;
            EXPECT_NE(what.find("truncated"), std::string::npos) << n << ": " << what;
        }
    }
}

TEST(CheckpointFormat, EveryFlippedByteIsRefused) {
    const std::string bytes = EncodeCheckpoint(SmallCheckpoint());
    for (size_t at = 0; at < bytes.size(); at += (at < 256 ? 1 : 1009)) {
        std::string bad = bytes;
        bad[at] = char(bad[at] ^ 0x10);
        EXPECT_THROW(DecodeCheckpoint(bad, "flip.ck"), Error) << "byte " << at;
    }
    std::string bad = bytes;
    bad[bytes.size() / 2] = char(bad[bytes.size() / 2] ^ 1);
    ExpectErrorContains([&] { DecodeCheckpoint(bad, "flip.ck"); }, "flip.ck: corrupt checkpoint");
}

/// `bytes` with its CRC recomputed: a file that passes the checksum but says something else.
std::string Resealed(std::string bytes) {
    const uint32_t crc = Crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
    std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
    return bytes;
}

TEST(CheckpointFormat, AnotherFormatOrStrataVersionIsRefusedByName) {
    std::string bytes = EncodeCheckpoint(SmallCheckpoint());
    std::string otherFormat = bytes;
    otherFormat[8] = char(kCheckpointFormat + 1);
    ExpectErrorContains([&] { DecodeCheckpoint(Resealed(otherFormat), "old.ck"); },
                        "old.ck: checkpoint format 2, this strata reads 1 only");
    Checkpoint other = SmallCheckpoint();
    other.strataVersion = "0.0.9";
    ExpectErrorContains([&] { DecodeCheckpoint(EncodeCheckpoint(other), "v.ck"); },
                        "written by strata 0.0.9, this is strata " + std::string(StrataVersion()));
    ExpectErrorContains([&] { DecodeCheckpoint("STRATAXX" + bytes.substr(8), "x.ck"); },
                        "x.ck: not a strata checkpoint");
}

TEST(CheckpointFormat, TheStampNamesTheCommit) {
    const std::string commit = StrataCommit();
    EXPECT_TRUE(std::regex_match(commit, std::regex("unknown|[0-9a-f]{12,}(-dirty-[0-9a-f]{8})?")))
        << commit;
    const std::string stamp = StrataVersion();
    EXPECT_EQ(stamp.substr(stamp.find(" (commit ")), " (commit " + commit + ")") << stamp;
}

/// This build's stamp with `commit` in place of its own.
std::string StampOfCommit(const std::string& commit) {
    const std::string stamp = StrataVersion(), open = " (commit ";
    return stamp.substr(0, stamp.find(open)) + open + commit + ")";
}

TEST(CheckpointFormat, ACheckpointOfAnotherCommitIsRefusedNamingBothBuilds) {
    const std::string commit = StrataCommit();
    const std::string clean = commit.substr(0, commit.find("-dirty-"));
    // Another commit; this commit clean and with other uncommitted changes; a build without git.
    // Each is refused unless it is this build's own stamp.
    for (const std::string& other :
         {std::string("0123456789ab"), clean, clean + "-dirty-01234567", std::string("unknown")}) {
        Checkpoint c = SmallCheckpoint();
        c.strataVersion = StampOfCommit(other);
        if (other == commit) continue;
        ExpectErrorContains([&] { DecodeCheckpoint(EncodeCheckpoint(c), "c.ck"); },
                            "c.ck: checkpoint written by strata " + c.strataVersion +
                                ", this is strata " + StrataVersion() +
                                ": a run resumes only with the strata build it began with");
    }
    Checkpoint same = SmallCheckpoint();
    same.strataVersion = StampOfCommit(commit);
    EXPECT_NO_THROW(DecodeCheckpoint(EncodeCheckpoint(same), "c.ck"));
}

TEST(CheckpointFormat, ParticleSetsThatAreNoneAreRefused) {
    Checkpoint twice = SmallCheckpoint();
    twice.state.engine.id[3] = twice.state.engine.id[4];
    ExpectErrorContains([&] { DecodeCheckpoint(EncodeCheckpoint(twice), "ids.ck"); },
                        "ids.ck: malformed checkpoint: particle creation ids");
    Checkpoint kind = SmallCheckpoint();
    kind.state.engine.pos[0].w = 7.0f;
    ExpectErrorContains([&] { DecodeCheckpoint(EncodeCheckpoint(kind), "kind.ck"); },
                        "has no valid kind");
    Checkpoint ragged = SmallCheckpoint();
    ragged.state.engine.vel.pop_back();
    ExpectErrorContains([&] { DecodeCheckpoint(EncodeCheckpoint(ragged), "ragged.ck"); },
                        "the velocities holds");
}

TEST(CheckpointFile, WritesAtomicallyAndReadsBack) {
    const fs::path dir = fs::temp_directory_path() / "strata_checkpoint_file_test";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string path = (dir / "run.checkpoint").string();
    ExpectErrorContains([&] { ReadCheckpoint(path); }, path + ": no checkpoint here");
    const Checkpoint a = SmallCheckpoint();
    WriteCheckpoint(path, a);
    WriteCheckpoint(path, a);  // over an existing one
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
        << "no temporary file is left beside the checkpoint";
    const Checkpoint b = ReadCheckpoint(path);
    EXPECT_TRUE(BitwiseEqual(a.state.engine.pos, b.state.engine.pos));
    fs::resize_file(path, fs::file_size(path) - 1);
    ExpectErrorContains([&] { ReadCheckpoint(path); }, path + ": truncated");
    ExpectErrorContains([&] { WriteCheckpoint((dir / "no" / "x").string(), a); }, "does not exist");
}

TEST(CheckpointFile, StateOfAnotherSceneIsRefused) {
    HostParticles p;
    const SimulationConfig c = SmallScene(Backend::Cpu, PressureSolver::Wcsph, p);
    Simulation sim(c, p);
    sim.Step();
    SimulationState s = sim.SaveState();
    s.engine.pos.pop_back();
    Simulation fresh(c, p);
    ExpectErrorContains([&] { fresh.RestoreState(s); }, "other particle arrays");
    Simulation stepped(c, p);
    stepped.Step();
    ExpectErrorContains([&] { stepped.RestoreState(sim.SaveState()); }, "fresh simulation only");
}

}  // namespace
}  // namespace strata
