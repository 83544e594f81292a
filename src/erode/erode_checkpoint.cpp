// Erode checkpoints: the run's identity (config, scene fingerprint, options), its comparison on
// resume, and the interval writer.
#include "src/erode/erode_checkpoint.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "src/common/checksum.h"
#include "src/common/error.h"
#include "src/params/param_table.h"
#include "src/params/preset_io.h"

namespace strata {

namespace fs = std::filesystem;

namespace {

/// Options as "key=value" lines; '\\' and a newline in a value are escaped.
void Put(std::string& out, std::string_view key, std::string_view value) {
    out.append(key);
    out += '=';
    for (const char c : value) {
        if (c == '\\')
            out += "\\\\";
        else if (c == '\n')
            out += "\\n";
        else
            out += c;
    }
    out += '\n';
}

std::string Unescape(std::string_view v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) {
        if (v[i] == '\\' && i + 1 < v.size()) {
            s += v[i + 1] == 'n' ? '\n' : v[i + 1];
            ++i;
        } else {
            s += v[i];
        }
    }
    return s;
}

/// An option a checkpoint records: text, repeated text (one line each), or numbers.
using OptionField =
    std::variant<std::string ErodeOptions::*, std::vector<std::string> ErodeOptions::*,
                 std::optional<uint32_t> ErodeOptions::*, bool ErodeOptions::*,
                 std::optional<std::array<int, 4>> ErodeOptions::*,
                 std::optional<std::array<double, 4>> ErodeOptions::*, size_t ErodeOptions::*>;

/// The options a checkpoint records, by key, in the order it writes them.
const std::pair<std::string_view, OptionField> kRecordedOptions[] = {
    {"input", &ErodeOptions::input},
    {"output", &ErodeOptions::output},
    {"preset", &ErodeOptions::preset},
    {"set", &ErodeOptions::overrides},
    {"of", &ErodeOptions::format},
    {"co", &ErodeOptions::creationOptions},
    {"masks", &ErodeOptions::masksDir},
    {"vdb", &ErodeOptions::vdbPath},
    {"render", &ErodeOptions::renderDir},
    {"device", &ErodeOptions::device},
    {"seed", &ErodeOptions::seed},
    {"no_dissolution", &ErodeOptions::noDissolution},
    {"srcwin", &ErodeOptions::srcWin},
    {"projwin", &ErodeOptions::projWin},
    {"max_memory", &ErodeOptions::maxMemory},
    {"checkpoint", &ErodeOptions::checkpointDir},
};

/// A number as the checkpoint writes it: integers in decimal, doubles as FormatDouble (exact).
template <class T>
std::string NumberText(T v) {
    if constexpr (std::is_floating_point_v<T>)
        return FormatDouble(v);
    else
        return std::to_string(v);
}

/// A window: its numbers separated by single spaces.
template <class T, size_t N>
std::string NumberText(const std::array<T, N>& w) {
    std::string s;
    for (size_t i = 0; i < N; ++i) {
        if (i > 0) s += ' ';
        s += NumberText(w[i]);
    }
    return s;
}

/// Writes one recorded option: text as it is, each repeated value on a line of its own, a flag
/// as 1 or 0; an unset seed or window and a zero memory limit not at all.
struct OptionWriter {
    std::string& out;
    const ErodeOptions& o;
    std::string_view key;

    void operator()(std::string ErodeOptions::*f) const { Put(out, key, o.*f); }
    void operator()(std::vector<std::string> ErodeOptions::*f) const {
        for (const std::string& v : o.*f) Put(out, key, v);
    }
    void operator()(bool ErodeOptions::*f) const { Put(out, key, o.*f ? "1" : "0"); }
    void operator()(size_t ErodeOptions::*f) const {
        if (o.*f > 0) Put(out, key, NumberText(o.*f));
    }
    template <class T>
    void operator()(std::optional<T> ErodeOptions::*f) const {
        if (o.*f) Put(out, key, NumberText(*(o.*f)));
    }
};

std::string EncodeOptions(const ErodeOptions& o) {
    std::string s;
    for (const auto& [key, field] : kRecordedOptions) std::visit(OptionWriter{s, o, key}, field);
    return s;
}

/// `count` numbers separated by single spaces, parsed locale-independently.
template <class T, size_t N>
std::array<T, N> Numbers(std::string_view text, const std::string& file, std::string_view key) {
    std::array<T, N> v{};
    const char* p = text.data();
    const char* end = text.data() + text.size();
    for (size_t i = 0; i < N; ++i) {
        const auto [next, ec] = std::from_chars(p, end, v[i]);
        if (ec != std::errc() || (i + 1 < N && (next == end || *next != ' ')))
            throw Error(file, "malformed options in the checkpoint: " + std::string(key));
        p = next + (i + 1 < N ? 1 : 0);
    }
    if (p != end) throw Error(file, "malformed options in the checkpoint: " + std::string(key));
    return v;
}

/// Reads one recorded option's value `v` back into its field (numbers locale-independently).
struct OptionReader {
    ErodeOptions& o;
    const std::string& v;
    const std::string& file;
    std::string_view key;

    void operator()(std::string ErodeOptions::*f) const { o.*f = v; }
    void operator()(std::vector<std::string> ErodeOptions::*f) const { (o.*f).push_back(v); }
    void operator()(bool ErodeOptions::*f) const { o.*f = v == "1"; }
    void operator()(size_t ErodeOptions::*f) const { o.*f = Numbers<size_t, 1>(v, file, key)[0]; }
    void operator()(std::optional<uint32_t> ErodeOptions::*f) const {
        o.*f = Numbers<uint32_t, 1>(v, file, key)[0];
    }
    template <class T, size_t N>
    void operator()(std::optional<std::array<T, N>> ErodeOptions::*f) const {
        o.*f = Numbers<T, N>(v, file, key);
    }
};

ErodeOptions DecodeOptions(const std::string& text, const std::string& file) {
    ErodeOptions o;
    o.overrides.clear();
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        const size_t eq = line.find('=');
        if (eq == std::string::npos) throw Error(file, "malformed options in the checkpoint");
        const std::string key = line.substr(0, eq);
        const std::string v = Unescape(std::string_view(line).substr(eq + 1));
        const auto recorded = std::find_if(std::begin(kRecordedOptions), std::end(kRecordedOptions),
                                           [&](const auto& r) { return r.first == key; });
        if (recorded == std::end(kRecordedOptions))
            throw Error(file, "unknown option '" + key + "' in the checkpoint");
        std::visit(OptionReader{o, v, file, key}, recorded->second);
    }
    if (o.output.empty()) throw Error(file, "the checkpoint records no output");
    return o;
}

/// The effective configuration with what changes no result (the checkpoint interval) at its
/// default.
std::string ComparableConfig(SceneConfig config) {
    config.sim.checkpointInterval = SimSettings{}.checkpointInterval;
    return WriteEffectiveConfig(config);
}

template <class T>
uint64_t HashVector(const std::vector<T>& v, uint64_t h) {
    const uint64_t n = v.size();
    h = Fnv1a64(&n, sizeof n, h);
    return v.empty() ? h : Fnv1a64(v.data(), v.size() * sizeof(T), h);
}

std::string SceneHash(const Heightfield& terrain, const HostParticles& p) {
    uint64_t h = kFnvStart;
    const int64_t size[2] = {terrain.width, terrain.height};
    h = Fnv1a64(size, sizeof size, h);
    h = HashVector(terrain.z, h);
    h = HashVector(terrain.valid, h);
    h = HashVector(p.pos, h);
    h = HashVector(p.vel, h);
    h = HashVector(p.activation, h);
    h = HashVector(p.energy, h);
    h = HashVector(p.layer, h);
    h = HashVector(p.dissolvedAt, h);
    h = HashVector(p.id, h);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

/// The first line where `a` and `b` differ, without its comment.
std::string FirstDifference(const std::string& a, const std::string& b) {
    std::istringstream sa(a), sb(b);
    std::string la, lb;
    for (int line = 1;; ++line) {
        const bool ha = bool(std::getline(sa, la)), hb = bool(std::getline(sb, lb));
        if (!ha && !hb) return "";
        if (ha && hb && la == lb) continue;
        auto bare = [](std::string s) {
            const size_t hash = s.find("  #");
            if (hash != std::string::npos) s.resize(hash);
            while (!s.empty() && s.back() == ' ') s.pop_back();
            return s.empty() ? std::string("(nothing)") : s;
        };
        return "line " + std::to_string(line) +
               " of the effective configuration: the checkpoint's " +
               (ha ? "'" + bare(la) + "'" : "(end)") + ", this run's " +
               (hb ? "'" + bare(lb) + "'" : "(end)");
    }
}

}  // namespace

std::string CheckpointFile(const std::string& dir) {
    return (fs::path(dir) / "erode.checkpoint").string();
}

ErodeRunIdentity IdentifyRun(const ErodeOptions& o, const SceneConfig& config,
                             const Heightfield& terrain, const BuiltScene& scene, Backend backend) {
    ErodeRunIdentity id;
    id.backend = BackendName(backend);
    id.config = ComparableConfig(config);
    id.sceneHash = SceneHash(terrain, scene.particles);
    id.options = EncodeOptions(o);
    std::error_code ec;
    id.cwd = fs::current_path(ec).string();
    return id;
}

void CheckSameRun(const Checkpoint& c, const ErodeRunIdentity& now, const std::string& file) {
    const std::string refuse = "checkpoint of another run: ";
    if (c.Meta("backend") != now.backend)
        throw Error(file, refuse + "written on the " + c.Meta("backend") +
                              " backend, this run is on " + now.backend +
                              " (results are bit-identical on one device only; give --device " +
                              c.Meta("backend") + ")");
    if (c.Meta("config") != now.config)
        throw Error(file, refuse + FirstDifference(c.Meta("config"), now.config));
    if (c.Meta("scene") != now.sceneHash)
        throw Error(file, refuse +
                              "the same configuration built another terrain or other particles "
                              "(another input file, or another strata build)");
}

ErodeOptions OptionsOfCheckpoint(const Checkpoint& c, const std::string& file) {
    ErodeOptions o = DecodeOptions(c.Meta("options"), file);
    const std::string cwd = c.Meta("cwd");
    std::error_code ec;
    bool relative = false;
    for (const std::string* path : {&o.input, &o.output, &o.masksDir, &o.vdbPath, &o.renderDir})
        relative = relative || (!path->empty() && fs::path(*path).is_relative());
    if (relative && fs::current_path(ec).string() != cwd)
        throw Error(file, "the run was started in " + cwd +
                              " with relative paths: resume it from there, or give its paths");
    return o;
}

ErodeCheckpointer::ErodeCheckpointer(std::string file, double interval, ErodeRunIdentity identity,
                                     double wallBefore, Clock::time_point start,
                                     const ErodeFrames* frames)
    : file_(std::move(file)),
      interval_(interval),
      identity_(std::move(identity)),
      wallBefore_(wallBefore),
      frames_(frames),
      start_(start),
      last_(Clock::now()) {}

bool ErodeCheckpointer::Due() const {
    return std::chrono::duration<double>(Clock::now() - last_).count() >= interval_;
}

void ErodeCheckpointer::Write(const Simulation& sim) {
    Checkpoint c;
    const double wall = wallBefore_ + std::chrono::duration<double>(Clock::now() - start_).count();
    c.meta = {{"backend", identity_.backend}, {"config", identity_.config},
              {"scene", identity_.sceneHash}, {"options", identity_.options},
              {"cwd", identity_.cwd},         {"wall_seconds", FormatDouble(wall)}};
    if (frames_) c.meta.emplace_back("frames", frames_->State());
    c.state = sim.SaveState();
    WriteCheckpoint(file_, c);
    last_ = Clock::now();
    ++written_;
}

ResumePoint ReadResumePoint(const ErodeOptions& o) {
    ResumePoint r;
    if (o.resumeDir.empty()) return r;
    r.file = CheckpointFile(o.resumeDir);
    r.emplace(ReadCheckpoint(r.file));
    return r;
}

ErodeOptions ResumedOptions(const ErodeOptions& given, const ResumePoint& resume) {
    ErodeOptions o = given.output.empty() ? OptionsOfCheckpoint(*resume, resume.file) : given;
    o.resumeDir = given.resumeDir;
    o.checkpointDir = given.checkpointDir.empty() ? given.resumeDir : given.checkpointDir;
    o.interrupted = given.interrupted;
    return o;
}

void CheckCheckpointOptions(const ErodeOptions& o, const ResumePoint& resume) {
    if (o.checkpointDir.empty()) return;
    const std::string file = CheckpointFile(o.checkpointDir);
    std::error_code ec;
    if (!resume && fs::exists(file, ec))
        throw UsageError("--checkpoint", file +
                                             " holds the checkpoint of an earlier run: continue "
                                             "it with --resume " +
                                             o.checkpointDir + ", or remove it");
}

void ResumeFrames(ErodeFrames& frames, const ResumePoint& resume, const MessageFn& say) {
    const std::string state = resume->Meta("frames");
    if (!state.empty())
        frames.Restore(state, resume.file);
    else if (say)
        say("the checkpoint's run wrote no time-lapse frames: this run's begin at t = " +
            FormatDouble(resume->state.stats.time) + " s, numbered from 0");
}

void RemoveStaleCheckpointTemps(const std::string& dir) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().filename().string().rfind("erode.tmp-", 0) == 0) fs::remove(it->path(), ec);
}

void RemoveCheckpoint(const std::string& dir) {
    std::error_code ec;
    fs::remove(CheckpointFile(dir), ec);
    RemoveStaleCheckpointTemps(dir);
}

double WallSecondsOf(const Checkpoint& c) {
    const std::string text = c.Meta("wall_seconds");
    double wall = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), wall);
    return ec == std::errc() && end == text.data() + text.size() && wall >= 0.0 ? wall : 0.0;
}

}  // namespace strata
