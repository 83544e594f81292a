// Time-lapse frames: interval bookkeeping, a frozen camera frame, numbered atomic PNG writes,
// and the writer's state as text for checkpoints.
#include "render/frame_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <system_error>

#include "render/heightfield_mesh.h"
#include "render/png_io.h"
#include "src/common/error.h"

namespace strata::render {

namespace {

/// Appends "key=v1 v2 ...\n", each value in the shortest text that reads back to it exactly.
template <class... T>
void PutLine(std::string& out, std::string_view key, T... values) {
    out.append(key);
    char separator = '=';
    auto put = [&](auto v) {
        char text[32];
        const auto end = std::to_chars(text, text + sizeof text, v).ptr;
        out += separator;
        out.append(text, end);
        separator = ' ';
    };
    (put(values), ...);
    out += '\n';
}

/// Reads the line "key=v1 v2 ...\n" at the front of `text` into `values` and drops it from
/// `text`; false (nothing read) when that line is not `key`'s. Throws strata::Error(source)
/// for a `key` line that does not hold exactly the values.
template <class... T>
bool GetLine(std::string_view& text, std::string_view key, const std::string& source,
             T&... values) {
    const size_t eol = text.find('\n');
    const std::string_view line = text.substr(0, eol);
    if (line.size() <= key.size() || line.substr(0, key.size()) != key || line[key.size()] != '=')
        return false;
    const char* p = line.data() + key.size();
    const char* const end = line.data() + line.size();
    bool ok = eol != std::string_view::npos;
    char separator = '=';
    auto get = [&](auto& v) {
        ok = ok && p != end && *p == separator;
        if (!ok) return;
        const auto [next, ec] = std::from_chars(p + 1, end, v);
        ok = ec == std::errc();
        p = next;
        separator = ' ';
    };
    (get(values), ...);
    if (!ok || p != end)
        throw Error(source, "malformed time-lapse frame state: " + std::string(key));
    text.remove_prefix(eol + 1);
    return true;
}

bool AllFinite(std::initializer_list<double> values) {
    for (const double v : values)
        if (!std::isfinite(v)) return false;
    return true;
}

/// Removes frame_NNNNN.tmp-* in `directory`: AtomicOutput's temporary files of frames whose
/// writer was killed before it renamed them.
void RemoveFrameTemporaries(const std::string& directory) {
    std::error_code ec;
    for (std::filesystem::directory_iterator it(directory, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind("frame_", 0) == 0 && name.find(".tmp-") != std::string::npos) {
            std::error_code ignored;
            std::filesystem::remove(it->path(), ignored);
        }
    }
}

}  // namespace

TimeLapseWriter::TimeLapseWriter(std::string directory, RenderOptions options,
                                 double intervalSeconds)
    : directory_(std::move(directory)), options_(std::move(options)), interval_(intervalSeconds) {
    std::error_code error;
    std::filesystem::create_directories(directory_, error);
    if (error) throw Error(directory_, "cannot create frame directory: " + error.message());
}

bool TimeLapseWriter::Due(double simSeconds) const {
    return interval_ <= 0.0 || simSeconds + 1e-9 * interval_ >= nextTime_;
}

std::optional<std::string> TimeLapseWriter::Update(double simSeconds, const Heightfield& terrain,
                                                   const ColorFn& color) {
    if (!Due(simSeconds)) return std::nullopt;
    std::string path = RenderFrame(nextFrame_, terrain, color);
    ++nextFrame_;
    if (interval_ > 0.0) nextTime_ = (std::floor(simSeconds / interval_ + 1e-9) + 1.0) * interval_;
    return path;
}

std::string TimeLapseWriter::RenderFrame(int frame, const Heightfield& terrain,
                                         const ColorFn& color) {
    if (!frame_) {
        heights_ = HeightRange(terrain);
        skirtBase_ = SkirtBase(heights_.first, heights_.second);
    }
    const Mesh mesh = TerrainMesh(terrain, options_, skirtBase_);
    if (!frame_) frame_ = mesh.ComputeBounds();
    const ColorFn ramp = color ? color : ElevationColor(heights_.first, heights_.second);
    return WriteFrame(frame, RenderMeshes({{&mesh, ramp}}, options_, &*frame_));
}

std::string TimeLapseWriter::WriteFrame(int frame, const Image& image) const {
    const std::string path = FramePath(directory_, frame);
    WritePng(path, image);
    return path;
}

std::string TimeLapseWriter::SaveState() const {
    std::string s;
    PutLine(s, "next_time", nextTime_);
    PutLine(s, "next_frame", nextFrame_);
    if (frame_) {
        const Bounds& b = *frame_;
        PutLine(s, "first_frame", b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2],
                skirtBase_, heights_.first, heights_.second);
    }
    return s;
}

void TimeLapseWriter::RestoreState(std::string_view state, const std::string& source) {
    double nextTime = 0.0;
    int nextFrame = 0;
    Bounds b;
    float skirtBase = 0.0f;
    std::pair<float, float> heights{0.0f, 0.0f};
    const bool hasTimes = GetLine(state, "next_time", source, nextTime) &&
                          GetLine(state, "next_frame", source, nextFrame);
    const bool framed =
        hasTimes && GetLine(state, "first_frame", source, b.min[0], b.min[1], b.min[2], b.max[0],
                            b.max[1], b.max[2], skirtBase, heights.first, heights.second);
    if (!hasTimes || !state.empty())
        throw Error(source,
                    "malformed time-lapse frame state: not next_time, next_frame and "
                    "first_frame lines");
    if (!AllFinite({nextTime, b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2], skirtBase,
                    heights.first, heights.second}) ||
        nextTime < 0.0 || nextFrame < 0)
        throw Error(source, "malformed time-lapse frame state: a negative or non-finite value");
    nextTime_ = nextTime;
    nextFrame_ = nextFrame;
    frame_ = framed ? std::optional<Bounds>(b) : std::nullopt;
    skirtBase_ = skirtBase;
    heights_ = heights;
    RemoveFrameTemporaries(directory_);
}

std::string TimeLapseWriter::FramePath(const std::string& directory, int frame) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", frame);
    return (std::filesystem::path(directory) / name).string();
}

}  // namespace strata::render
