// Time-lapse frames: interval bookkeeping, a frozen camera frame, numbered atomic PNG writes.
#include "render/frame_writer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "render/heightfield_mesh.h"
#include "render/png_io.h"
#include "src/common/error.h"

namespace strata::render {

TimeLapseWriter::TimeLapseWriter(std::string directory, RenderOptions options,
                                 double intervalSeconds)
    : directory_(std::move(directory)), options_(std::move(options)), interval_(intervalSeconds) {
    std::error_code error;
    std::filesystem::create_directories(directory_, error);
    if (error) throw Error(directory_, "cannot create frame directory: " + error.message());
}

std::optional<std::string> TimeLapseWriter::Update(double simSeconds, const Heightfield& terrain,
                                                   const ColorFn& color) {
    if (interval_ > 0.0 && simSeconds + 1e-9 * interval_ < nextTime_) return std::nullopt;
    std::string path = RenderFrame(nextFrame_, terrain, color);
    ++nextFrame_;
    if (interval_ > 0.0) nextTime_ = (std::floor(simSeconds / interval_ + 1e-9) + 1.0) * interval_;
    return path;
}

std::string TimeLapseWriter::RenderFrame(int frame, const Heightfield& terrain,
                                         const ColorFn& color) {
    if (!frame_) {
        const auto [lo, hi] = HeightRange(terrain);
        skirtBase_ = SkirtBase(lo, hi);
        ramp_ = ElevationColor(lo, hi);
    }
    const Mesh mesh = TerrainMesh(terrain, options_, skirtBase_);
    if (!frame_) frame_ = mesh.ComputeBounds();
    return WriteFrame(frame, RenderMeshes({{&mesh, color ? color : ramp_}}, options_, &*frame_));
}

std::string TimeLapseWriter::WriteFrame(int frame, const Image& image) const {
    const std::string path = FramePath(directory_, frame);
    WritePng(path, image);
    return path;
}

std::string TimeLapseWriter::FramePath(const std::string& directory, int frame) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", frame);
    return (std::filesystem::path(directory) / name).string();
}

}  // namespace strata::render
