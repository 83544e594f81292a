// Time-lapse frames: renders the terrain every N simulated seconds to DIR/frame_00012.png.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "render/color_volume.h"
#include "render/image.h"
#include "render/mesh.h"
#include "render/views.h"
#include "src/terrain/heightfield.h"

namespace strata::render {

/// Writes numbered orbit-view frames. The camera framing, skirt base and default colour range
/// are fixed by the first frame, so the picture does not jump as the terrain erodes.
class TimeLapseWriter {
  public:
    /// Frames go to `directory` (created if missing), one every `intervalSeconds` of
    /// simulated time (<= 0: every Update call).
    TimeLapseWriter(std::string directory, RenderOptions options, double intervalSeconds);

    /// Whether Update at `simSeconds` renders a frame (a caller may skip making the terrain).
    bool Due(double simSeconds) const;

    /// Call after each simulation step: renders the next frame if `simSeconds` has reached
    /// the next multiple of the interval. Returns the path written, or nothing.
    std::optional<std::string> Update(double simSeconds, const Heightfield& terrain,
                                      const ColorFn& color = {});

    /// Renders `terrain` as frame `frame` and returns its path. Throws strata::Error.
    std::string RenderFrame(int frame, const Heightfield& terrain, const ColorFn& color = {});

    /// Writes an already rendered image as frame `frame` and returns its path.
    std::string WriteFrame(int frame, const Image& image) const;

    /// The next frame number Update will write.
    int NextFrame() const { return nextFrame_; }

    /// What the writer keeps between frames (the next frame's time and number, what the first
    /// frame fixed), as text lines of exact numbers: a writer given it by RestoreState, in
    /// another process too (a resumed run), writes the frames this one would have written.
    std::string SaveState() const;
    /// Goes on from SaveState's `state`; throws strata::Error(source) when it is not one.
    /// Removes the temporary files of frames whose writing a kill interrupted (the frame is
    /// written again), so the directory holds the frames alone.
    void RestoreState(std::string_view state, const std::string& source);

    /// DIR/frame_%05d.png.
    static std::string FramePath(const std::string& directory, int frame);

  private:
    std::string directory_;
    RenderOptions options_;
    double interval_;
    double nextTime_ = 0.0;
    int nextFrame_ = 0;
    std::optional<Bounds> frame_;            ///< the camera's box, from the first frame
    float skirtBase_ = 0.0f;                 ///< from the first frame's height range
    std::pair<float, float> heights_{0, 0};  ///< the default colour ramp's range (first frame)
};

}  // namespace strata::render
