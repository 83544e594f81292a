// `strata erode --checkpoint / --resume` from the command line (issue 18's targets): killed with
// SIGKILL at 5 random points and resumed, every output equals the uninterrupted run's bit for
// bit, time-lapse frames too; SIGINT and SIGTERM stop with 130 / 143, a checkpoint and no
// output; checkpoints of another run, corrupt ones and missing ones are refused by name.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/cli/run_strata.h"
#include "tests/common/file_tree.h"

namespace strata::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A small, fast scene: coastal-arch at 0.8 m (3.6 k particles), 1200 steps, checkpoints every
// 0.2 s of wall time.
const std::vector<std::string> kScene = {
    "--preset", "coastal-arch",   "--set", "sim.spacing=0.8",
    "--set",    "sim.duration=6", "--set", "sim.checkpoint_interval=0.2"};

fs::path Scratch(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("strata_cli_checkpoint_" + name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

/// True once `pid` has exited (it is then reaped: `code` holds Wait's value).
bool Exited(pid_t pid, int& code) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) != pid) return false;
    code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return true;
}

using test::FileTree;
using test::ReadBytes;

/// The run summary reports the wall time, the one figure no two runs share.
std::string WithoutWallTime(const std::string& summary) {
    return std::regex_replace(summary, std::regex("wall [0-9.]+ s"), "wall * s");
}

/// Every output of `a` and `b`, compared bit for bit (the summary's wall time aside).
void ExpectSameOutputs(const fs::path& a, const fs::path& b, const std::string& what) {
    const auto fa = FileTree(a), fb = FileTree(b);
    ASSERT_FALSE(fa.empty());
    std::vector<std::string> names, otherNames;
    for (const auto& [name, bytes] : fa) names.push_back(name);
    for (const auto& [name, bytes] : fb) otherNames.push_back(name);
    ASSERT_EQ(names, otherNames) << what << ": another set of files";
    for (const auto& [name, bytes] : fa) {
        const std::string& other = fb.at(name);
        if (name == "run.summary.txt")
            EXPECT_EQ(WithoutWallTime(bytes), WithoutWallTime(other)) << what << ": " << name;
        else
            EXPECT_TRUE(bytes == other) << what << ": " << name << " differs";
    }
}

std::vector<std::string> Args(const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> a = {"-q", "erode"};
    a.insert(a.end(), kScene.begin(), kScene.end());
    a.push_back(out.string());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

std::string Join(const std::vector<std::string>& args) {
    std::string s;
    for (const std::string& a : args) s += (s.empty() ? "'" : " '") + a + "'";
    return s;
}

bool Contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// The uninterrupted run into `out` (moved to `keep`), and when, after its start, its first
/// checkpoint and its first output appeared: the simulation runs between the two.
struct Reference {
    double firstCheckpoint = 0.0, firstOutput = 0.0;
};

Reference RunReference(const fs::path& base, const fs::path& out, const fs::path& keep) {
    Reference r;
    const fs::path ck = base / "ck_reference";
    const auto start = Clock::now();
    const pid_t pid =
        SpawnStrata(Args(out, {"--checkpoint", ck.string()}), (base / "reference.log").string());
    EXPECT_GT(pid, 0);
    int code = -1;
    while (!Exited(pid, code)) {
        const double t = std::chrono::duration<double>(Clock::now() - start).count();
        if (r.firstCheckpoint == 0.0 && fs::exists(ck / "erode.checkpoint")) r.firstCheckpoint = t;
        if (r.firstOutput == 0.0 && fs::exists(out / "heightmap.tif")) r.firstOutput = t;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    EXPECT_EQ(code, 0) << ReadBytes(base / "reference.log");
    EXPECT_FALSE(fs::exists(ck / "erode.checkpoint")) << "a finished run keeps no checkpoint";
    fs::rename(out, keep);
    return r;
}

TEST(CliCheckpoint, KilledAtFiveRandomPointsAndResumedEqualsTheUninterruptedRun) {
    const fs::path base = Scratch("kill");
    const fs::path out = base / "out", ref = base / "reference";
    const Reference timing = RunReference(base, out, ref);
    ASSERT_GT(timing.firstCheckpoint, 0.0) << "the reference wrote no checkpoint";
    ASSERT_GT(timing.firstOutput, timing.firstCheckpoint);
    std::mt19937 random(18);  // issue 18: the kill points are random, and the same every run
    std::uniform_real_distribution<double> within(0.05, 0.95);
    int identical = 0;
    std::string steps;
    for (int i = 0; i < 5; ++i) {
        const fs::path ck = base / ("ck_" + std::to_string(i));
        double fraction = within(random);
        bool killedInSimulation = false;
        // A loaded machine may finish the simulation sooner than the reference (never later
        // than the kill: then the point is drawn again, earlier).
        for (int attempt = 0; attempt < 4 && !killedInSimulation; ++attempt, fraction *= 0.5) {
            fs::remove_all(out);
            fs::remove_all(ck);
            const double at =
                timing.firstCheckpoint + fraction * (timing.firstOutput - timing.firstCheckpoint);
            const auto start = Clock::now();
            const pid_t pid = SpawnStrata(Args(out, {"--checkpoint", ck.string()}),
                                          (base / "killed.log").string());
            ASSERT_GT(pid, 0);
            int code = -1;
            bool exited = false;
            while (!(exited = Exited(pid, code)) &&
                   (std::chrono::duration<double>(Clock::now() - start).count() < at ||
                    !fs::exists(ck / "erode.checkpoint")))
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            if (exited) continue;
            kill(pid, SIGKILL);
            EXPECT_EQ(WaitStrata(pid), 128 + SIGKILL);
            killedInSimulation = !fs::exists(out / "heightmap.tif");
        }
        ASSERT_TRUE(killedInSimulation) << "kill " << i << " never fell inside the simulation";
        // Half resume with the whole command line, half with the checkpoint's own options
        // (without -q: the run says where it resumes).
        std::vector<std::string> resume = {"erode", "--resume", ck.string()};
        if (i % 2 == 0) {
            resume = Args(out, {"--resume", ck.string()});
            resume.erase(resume.begin());
        }
        const RunResult r = RunStrata(Join(resume));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        std::smatch m;
        ASSERT_TRUE(std::regex_search(r.output, m, std::regex("at step ([0-9]+), t = ")))
            << r.output;
        steps.append(" ").append(m[1].str());
        const int before = ::testing::Test::HasFailure() ? 1 : 0;
        ExpectSameOutputs(ref, out, "kill " + std::to_string(i));
        identical += !before && !::testing::Test::HasFailure();
        EXPECT_FALSE(fs::exists(ck / "erode.checkpoint")) << "the resumed run finished";
    }
    EXPECT_EQ(identical, 5);
    std::cout << "[ resumed ] at steps" << steps << " of 1200: " << identical << "/5 identical\n";
}

TEST(CliCheckpoint, SigintKeepsACheckpointNoOutputAndResumesToTheSameOutputs) {
    const fs::path base = Scratch("sigint");
    const fs::path out = base / "out", ref = base / "reference", ck = base / "ck";
    RunReference(base, out, ref);
    // Outputs of an earlier run in place: an interrupted run must leave them as they were.
    fs::copy(ref, out, fs::copy_options::recursive);
    const auto before = FileTree(out);
    const pid_t pid =
        SpawnStrata(Args(out, {"--checkpoint", ck.string()}), (base / "sigint.log").string());
    ASSERT_GT(pid, 0);
    while (!fs::exists(ck / "erode.checkpoint"))
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    kill(pid, SIGINT);
    EXPECT_EQ(WaitStrata(pid), 130) << ReadBytes(base / "sigint.log");
    const std::string log = ReadBytes(base / "sigint.log");
    EXPECT_TRUE(Contains(log, "interrupted by SIGINT")) << log;
    EXPECT_TRUE(Contains(log, "--resume " + ck.string())) << log;
    EXPECT_TRUE(FileTree(out) == before) << "the interrupted run changed or added an output";
    ASSERT_TRUE(fs::exists(ck / "erode.checkpoint"));
    EXPECT_EQ(std::distance(fs::directory_iterator(ck), fs::directory_iterator()), 1)
        << "a temporary file was left beside the checkpoint";
    fs::remove_all(out);
    const RunResult r = RunStrata(Join(Args(out, {"--resume", ck.string()})));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ExpectSameOutputs(ref, out, "resumed after SIGINT");
}

TEST(CliCheckpoint, SigtermStopsWith143AndItsCheckpointRefusesAnotherRun) {
    const fs::path base = Scratch("sigterm");
    const fs::path out = base / "out", ck = base / "ck";
    const pid_t pid =
        SpawnStrata(Args(out, {"--checkpoint", ck.string()}), (base / "sigterm.log").string());
    ASSERT_GT(pid, 0);
    while (!fs::exists(ck / "erode.checkpoint"))
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    kill(pid, SIGTERM);
    EXPECT_EQ(WaitStrata(pid), 143) << ReadBytes(base / "sigterm.log");
    EXPECT_TRUE(FileTree(out).empty()) << "an output or a temporary file was left";
    const std::string file = (ck / "erode.checkpoint").string();

    // Another configuration: refused, naming the file and the first line that differs.
    RunResult r = RunStrata(Join(Args(out, {"--resume", ck.string(), "--set", "sim.cfl=0.3"})));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(Contains(r.output, file + ": checkpoint of another run")) << r.output;
    EXPECT_TRUE(Contains(r.output, "cfl = 0.4")) << r.output;
    EXPECT_TRUE(Contains(r.output, "cfl = 0.3")) << r.output;
    // Another preset.
    r = RunStrata("-q erode --preset sea-stacks --set sim.spacing=1 " + out.string() +
                  " --resume " + ck.string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(Contains(r.output, file + ": checkpoint of another run")) << r.output;
    // A fresh run over a checkpoint would lose it.
    r = RunStrata(Join(Args(out, {"--checkpoint", ck.string()})));
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "holds the checkpoint of an earlier run")) << r.output;
    // A missing checkpoint.
    r = RunStrata(Join(Args(out, {"--resume", (base / "nowhere").string()})));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(Contains(r.output, "nowhere/erode.checkpoint: no checkpoint here")) << r.output;

    // Corrupt and truncated copies.
    const std::string bytes = ReadBytes(file);
    const fs::path bad = base / "bad";
    fs::create_directories(bad);
    std::string flipped = bytes;
    flipped[bytes.size() / 2] = char(flipped[bytes.size() / 2] ^ 0x40);
    std::ofstream(bad / "erode.checkpoint", std::ios::binary) << flipped;
    r = RunStrata(Join(Args(out, {"--resume", bad.string()})));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(Contains(r.output, (bad / "erode.checkpoint").string() + ": corrupt checkpoint"))
        << r.output;
    std::ofstream(bad / "erode.checkpoint", std::ios::binary | std::ios::trunc)
        << bytes.substr(0, bytes.size() / 3);
    r = RunStrata(Join(Args(out, {"--resume", bad.string()})));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(Contains(r.output, "truncated")) << r.output;
    EXPECT_TRUE(FileTree(out).empty()) << "a refused resume wrote something";

    // The checkpoint interval changes no result: a resume with another one is this run.
    r = RunStrata(Join(Args(out, {"--resume", ck.string(), "--set", "sim.checkpoint_interval=1"})));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(out / "heightmap.tif"));
    EXPECT_FALSE(fs::exists(file)) << "the finished run removes its checkpoint";
}

// Time-lapse frames: a third of the scene's time (2 s, 400 steps), a frame every 0.4 s (6).
const std::vector<std::string> kFrames = {"--set", "sim.duration=2", "--set",
                                          "sim.frame_interval=0.4"};

std::vector<std::string> FrameArgs(const fs::path& out, std::vector<std::string> extra) {
    extra.insert(extra.end(), kFrames.begin(), kFrames.end());
    return Args(out, extra);
}

TEST(CliCheckpoint, KilledOrStoppedWithFramesAndResumedWritesTheUninterruptedRunsFrames) {
    const fs::path base = Scratch("frames");
    const fs::path out = base / "out", ref = base / "reference", frames = out / "render/frames";
    // The uninterrupted run, without checkpoints.
    RunResult r = RunStrata(Join(FrameArgs(out, {})));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    fs::rename(out, ref);
    ASSERT_TRUE(fs::exists(ref / "render/frames/frame_00005.png"));
    ASSERT_FALSE(fs::exists(ref / "render/frames/frame_00006.png"));
    for (const int signal : {SIGKILL, SIGINT}) {
        const std::string what = signal == SIGKILL ? "SIGKILL" : "SIGINT";
        const fs::path ck = base / ("ck_" + what);
        fs::remove_all(out);
        const pid_t pid =
            SpawnStrata(FrameArgs(out, {"--checkpoint", ck.string()}), (base / "run.log").string());
        ASSERT_GT(pid, 0);
        // Stopped after frame 2 (t = 0.8 s) and a checkpoint.
        int code = -1;
        bool exited = false;
        while (!(exited = Exited(pid, code)) &&
               !(fs::exists(frames / "frame_00002.png") && fs::exists(ck / "erode.checkpoint")))
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ASSERT_FALSE(exited) << what << ": the run ended first\n" << ReadBytes(base / "run.log");
        kill(pid, signal);
        EXPECT_EQ(WaitStrata(pid), signal == SIGKILL ? 128 + SIGKILL : 130) << what;
        if (signal == SIGINT) {
            EXPECT_TRUE(Contains(ReadBytes(base / "run.log"),
                                 "nothing was written but time-lapse frames and the checkpoint"))
                << ReadBytes(base / "run.log");
        }
        ASSERT_FALSE(fs::exists(out / "heightmap.tif")) << what << " fell after the simulation";
        for (const char* frame : {"frame_00000.png", "frame_00001.png", "frame_00002.png"})
            EXPECT_TRUE(ReadBytes(frames / frame) == ReadBytes(ref / "render/frames" / frame))
                << what << ": " << frame << " before the resume";
        r = RunStrata(Join(FrameArgs(out, {"--resume", ck.string()})));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        ExpectSameOutputs(ref, out, "frames, resumed after " + what);
    }
}

TEST(CliCheckpoint, BadCheckpointOptionsAreUsageErrors) {
    const fs::path base = Scratch("options");
    RunResult r = RunStrata(Join(Args(base / "out", {"--checkpoint", (base / "ck").string(),
                                                     "--set", "sim.checkpoint_interval=-1"})));
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "sim.checkpoint_interval")) << r.output;
    r = RunStrata("erode --checkpoint " + (base / "ck").string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "no output given")) << r.output;
}

}  // namespace
}  // namespace strata::test
