// Checkpoint encoding, decoding with every check a hostile or damaged file needs, and the
// atomic, synced write.
#include "src/checkpoint/checkpoint_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/common/atomic_file.h"
#include "src/common/checksum.h"
#include "src/common/error.h"

namespace strata {

namespace {

constexpr char kMagic[8] = {'S', 'T', 'R', 'A', 'T', 'A', 'C', 'K'};
constexpr uint32_t kByteOrderMark = 0x01020304u;
constexpr size_t kHeaderBytes = 8 + 4 + 4 + 8;  // magic, format, byte order, payload size
constexpr size_t kTrailerBytes = 4;             // CRC-32

/// Appends plain values and arrays to a byte string.
class Writer {
  public:
    template <class T>
    void Value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    void Text(std::string_view s) {
        Value(uint64_t(s.size()));
        out_.append(s);
    }
    template <class T>
    void Array(const std::vector<T>& v) {
        Value(uint64_t(v.size()));
        out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    std::string& bytes() { return out_; }

  private:
    std::string out_;
};

/// Reads what Writer wrote, never past the end: a short or malformed payload throws.
class Reader {
  public:
    Reader(std::string_view bytes, const std::string& file) : in_(bytes), file_(file) {}
    template <class T>
    T Value(const char* what) {
        static_assert(std::is_trivially_copyable_v<T>);
        Need(sizeof(T), what);
        T v;
        std::memcpy(&v, in_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return v;
    }
    std::string Text(const char* what) {
        const uint64_t n = Value<uint64_t>(what);
        Need(n, what);
        std::string s(in_.substr(at_, size_t(n)));
        at_ += size_t(n);
        return s;
    }
    /// An array of `expected` elements (any count when expected is SIZE_MAX).
    template <class T>
    std::vector<T> Array(const char* what, size_t expected) {
        const uint64_t n = Value<uint64_t>(what);
        if (expected != SIZE_MAX && n != expected)
            Fail(std::string(what) + " holds " + std::to_string(n) + " values, not " +
                 std::to_string(expected));
        if (n > (in_.size() - at_) / sizeof(T)) Need(SIZE_MAX, what);
        std::vector<T> v(static_cast<size_t>(n));
        if (n > 0) std::memcpy(v.data(), in_.data() + at_, size_t(n) * sizeof(T));
        at_ += size_t(n) * sizeof(T);
        return v;
    }
    bool AtEnd() const { return at_ == in_.size(); }
    [[noreturn]] void Fail(const std::string& what) const {
        throw Error(file_, "malformed checkpoint: " + what);
    }

  private:
    void Need(uint64_t n, const char* what) const {
        if (n > in_.size() - at_) Fail(std::string("its payload ends inside ") + what);
    }
    std::string_view in_;
    const std::string& file_;
    size_t at_ = 0;
};

void EncodeStats(Writer& w, const TimeStepStats& s) {
    w.Value(int64_t(s.steps));
    w.Value(s.time);
    w.Value(s.dtMin);
    w.Value(s.dtMax);
    w.Value(s.lastDt);
    w.Value(s.maxSpeed);
    w.Value(int64_t(s.densityIterations));
    w.Value(int64_t(s.divergenceIterations));
    w.Value(int32_t(s.maxDensityIterations));
    w.Value(int64_t(s.unconvergedSolves));
    w.Value(int64_t(s.clampedAtDomain));
}

TimeStepStats DecodeStats(Reader& r) {
    TimeStepStats s;
    s.steps = long(r.Value<int64_t>("the step count"));
    s.time = r.Value<double>("the time");
    s.dtMin = r.Value<float>("the step statistics");
    s.dtMax = r.Value<float>("the step statistics");
    s.lastDt = r.Value<float>("the step statistics");
    s.maxSpeed = r.Value<float>("the step statistics");
    s.densityIterations = long(r.Value<int64_t>("the solver statistics"));
    s.divergenceIterations = long(r.Value<int64_t>("the solver statistics"));
    s.maxDensityIterations = int(r.Value<int32_t>("the solver statistics"));
    s.unconvergedSolves = long(r.Value<int64_t>("the solver statistics"));
    s.clampedAtDomain = long(r.Value<int64_t>("the domain clamp count"));
    if (s.steps < 0 || !(s.time >= 0.0)) r.Fail("negative step count or time");
    return s;
}

/// The engine arrays must be one particle set: creation ids 0..n-1 once each (later stages
/// index by them), kinds that exist, a dissolution time on dissolved particles only.
void CheckParticles(const Reader& r, const EngineState& e) {
    std::vector<bool> seen(e.id.size(), false);
    for (size_t i = 0; i < e.id.size(); ++i) {
        const uint32_t id = e.id[i];
        if (id >= seen.size() || seen[id])
            r.Fail("particle creation ids are not 0.." + std::to_string(seen.size() - 1) +
                   " once each (id " + std::to_string(id) + " at " + std::to_string(i) + ")");
        seen[id] = true;
        const float w = e.pos[i].w;
        if (!(w == 0.0f || w == 1.0f || w == 2.0f || w == 3.0f))
            r.Fail("particle " + std::to_string(id) + " has no valid kind");
    }
}

std::string FileError(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace

std::string Checkpoint::Meta(std::string_view key) const {
    for (const auto& [k, v] : meta)
        if (k == key) return v;
    return "";
}

std::string EncodeCheckpoint(const Checkpoint& c) {
    Writer payload;
    payload.Text(c.strataVersion);
    payload.Value(uint32_t(c.meta.size()));
    for (const auto& [key, value] : c.meta) {
        payload.Text(key);
        payload.Text(value);
    }
    EncodeStats(payload, c.state.stats);
    payload.Value(uint8_t(c.state.solidChanged));
    payload.Value(uint8_t(c.state.rockDissolvedSinceLabel));
    const EngineState& e = c.state.engine;
    payload.Value(e.lastDt);
    payload.Array(e.pos);
    payload.Array(e.vel);
    payload.Array(e.rhoP);
    payload.Array(e.solidField);
    payload.Array(e.kSum);
    payload.Array(e.energy);
    payload.Array(e.activation);
    payload.Array(e.dissolvedAt);
    payload.Array(e.layer);
    payload.Array(e.id);

    Writer file;
    file.bytes().append(kMagic, sizeof kMagic);
    file.Value(kCheckpointFormat);
    file.Value(kByteOrderMark);
    file.Value(uint64_t(payload.bytes().size()));
    file.bytes() += payload.bytes();
    file.Value(Crc32(file.bytes()));
    return std::move(file.bytes());
}

Checkpoint DecodeCheckpoint(std::string_view bytes, const std::string& file) {
    if (bytes.size() < kHeaderBytes + kTrailerBytes)
        throw Error(file, "truncated checkpoint: " + std::to_string(bytes.size()) +
                              " bytes, shorter than any checkpoint's header");
    if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        throw Error(file, "not a strata checkpoint (it does not start with STRATACK)");
    Reader header(bytes.substr(sizeof kMagic), file);
    const uint32_t format = header.Value<uint32_t>("the format");
    if (format != kCheckpointFormat)
        throw Error(file, "checkpoint format " + std::to_string(format) + ", this strata reads " +
                              std::to_string(kCheckpointFormat) + " only");
    if (header.Value<uint32_t>("the byte order") != kByteOrderMark)
        throw Error(file, "checkpoint written on a machine of the other byte order");
    const uint64_t payloadBytes = header.Value<uint64_t>("the payload size");
    const uint64_t expected = kHeaderBytes + payloadBytes + kTrailerBytes;
    if (payloadBytes > bytes.size() || expected != bytes.size())
        throw Error(file, "truncated or extended checkpoint: " + std::to_string(bytes.size()) +
                              " bytes, its header says " +
                              (payloadBytes > bytes.size() ? "more" : std::to_string(expected)));
    uint32_t stored;
    std::memcpy(&stored, bytes.data() + bytes.size() - kTrailerBytes, sizeof stored);
    const uint32_t actual = Crc32(bytes.substr(0, bytes.size() - kTrailerBytes));
    if (stored != actual) {
        std::ostringstream s;
        s << "corrupt checkpoint: CRC-32 " << std::hex << actual << " of its contents, " << stored
          << " recorded";
        throw Error(file, s.str());
    }

    Reader r(bytes.substr(kHeaderBytes, size_t(payloadBytes)), file);
    Checkpoint c;
    c.strataVersion = r.Text("the strata version");
    // Another commit's solver may take other steps, so only the same stamp resumes. Builds of
    // an unknown commit (no git: a source tarball) all carry "unknown": one resumes another's
    // checkpoints of the same version, as the version alone was the stamp before commits, but
    // never a known commit's, nor the other way round.
    if (c.strataVersion != StrataVersion())
        throw Error(file, "checkpoint written by strata " + c.strataVersion + ", this is strata " +
                              StrataVersion() +
                              ": a run resumes only with the strata build it began with");
    const uint32_t metaCount = r.Value<uint32_t>("the run's description");
    for (uint32_t i = 0; i < metaCount; ++i) {
        std::string key = r.Text("the run's description");
        c.meta.emplace_back(std::move(key), r.Text("the run's description"));
    }
    c.state.stats = DecodeStats(r);
    c.state.solidChanged = r.Value<uint8_t>("the flags") != 0;
    c.state.rockDissolvedSinceLabel = r.Value<uint8_t>("the flags") != 0;
    EngineState& e = c.state.engine;
    e.lastDt = r.Value<float>("the last step");
    e.pos = r.Array<Vec4>("the positions", SIZE_MAX);
    const size_t n = e.pos.size();
    if (n == 0) r.Fail("no particles");
    e.vel = r.Array<Vec4>("the velocities", n);
    e.rhoP = r.Array<Vec2>("the densities", n);
    e.solidField = r.Array<Vec2>("the rock colour field", n);
    e.kSum = r.Array<Vec2>("the DFSPH sums", SIZE_MAX);
    if (!e.kSum.empty() && e.kSum.size() != n) r.Fail("the DFSPH sums are not one per particle");
    e.energy = r.Array<float>("the excitations", n);
    e.activation = r.Array<float>("the activation energies", n);
    e.dissolvedAt = r.Array<float>("the dissolution times", n);
    e.layer = r.Array<int32_t>("the layers", n);
    e.id = r.Array<uint32_t>("the creation ids", n);
    if (!r.AtEnd()) r.Fail("bytes after the particle arrays");
    CheckParticles(r, e);
    return c;
}

void WriteCheckpoint(const std::string& path, const Checkpoint& checkpoint) {
    const std::string bytes = EncodeCheckpoint(checkpoint);
    AtomicOutput out(path);
    const int fd = ::open(out.TempPath().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw Error(path, FileError("cannot create " + out.TempPath()));
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string why = FileError("cannot write " + out.TempPath());
            ::close(fd);
            throw Error(path, why);
        }
        done += size_t(n);
    }
    // The rename must not reach the disk before the data does (a crash would leave an empty
    // checkpoint in place of the last good one).
    const bool synced = ::fsync(fd) == 0;
    if (!synced) {
        const std::string why = FileError("cannot flush " + out.TempPath());
        ::close(fd);
        throw Error(path, why);
    }
    if (::close(fd) != 0) throw Error(path, FileError("cannot close " + out.TempPath()));
    out.Commit();
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    const int dirFd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
        ::fsync(dirFd);
        ::close(dirFd);
    }
}

Checkpoint ReadCheckpoint(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(path, "no checkpoint here (the file does not exist)");
    std::ifstream f(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (!f.good() && !f.eof()) throw Error(path, "cannot read the checkpoint");
    return DecodeCheckpoint(bytes, path);
}

}  // namespace strata
