// Checkpoints of `strata erode` (--checkpoint DIR, --resume DIR): what identifies a run, the
// refusal of another run's checkpoint, and the writer the step loop calls.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "src/checkpoint/checkpoint_file.h"
#include "src/erode/erode_io.h"
#include "src/erode/erode_run.h"

namespace strata {

/// The checkpoint file of a --checkpoint / --resume folder.
std::string CheckpointFile(const std::string& dir);

/// What a run is, as its checkpoints record it. A checkpoint resumes only the run it came from:
/// the same backend (results are bit-identical on one device only), the same effective
/// configuration (sim.checkpoint_interval aside: it changes no result) and the same terrain
/// and initial particles (which also catches a changed input file or scene builder).
struct ErodeRunIdentity {
    std::string backend;
    std::string config;
    std::string sceneHash;  ///< FNV-1a 64 of the terrain and the initial particles, in hex
    std::string options;    ///< the command's options, for `strata erode --resume DIR` alone
    std::string cwd;        ///< where they were given (relative paths are relative to it)
};

ErodeRunIdentity IdentifyRun(const ErodeOptions& o, const SceneConfig& config,
                             const Heightfield& terrain, const BuiltScene& scene, Backend backend);

/// Throws strata::Error(file) naming what differs between the checkpoint's run and `now`.
void CheckSameRun(const Checkpoint& checkpoint, const ErodeRunIdentity& now,
                  const std::string& file);

/// The options of the run that wrote `checkpoint` (`strata erode --resume DIR` with no paths).
/// Throws strata::Error(file) when they were given relative to another working directory.
ErodeOptions OptionsOfCheckpoint(const Checkpoint& checkpoint, const std::string& file);

/// Writes the checkpoints of one run: after a step once `interval` seconds of wall time have
/// passed since the last one (or the start), and on request (a stop signal).
class ErodeCheckpointer {
  public:
    using Clock = std::chrono::steady_clock;
    /// `wallBefore`: wall seconds the run spent before `start` (earlier runs it resumes).
    /// `frames`: the run's time-lapse writer, whose state each checkpoint carries (or nullptr).
    ErodeCheckpointer(std::string file, double interval, ErodeRunIdentity identity,
                      double wallBefore, Clock::time_point start, const ErodeFrames* frames);
    bool Due() const;
    void Write(const Simulation& sim);
    const std::string& file() const { return file_; }
    int written() const { return written_; }

  private:
    std::string file_;
    double interval_;
    ErodeRunIdentity identity_;
    double wallBefore_;
    const ErodeFrames* frames_;
    Clock::time_point start_, last_;
    int written_ = 0;
};

/// Wall seconds recorded in a checkpoint (what the resumed run had spent before it).
double WallSecondsOf(const Checkpoint& checkpoint);

/// A checkpoint to resume (empty without --resume), with its file's path for messages.
struct ResumePoint : std::optional<Checkpoint> {
    std::string file;
};

/// The checkpoint of --resume DIR, read and checked (ReadCheckpoint's refusals).
ResumePoint ReadResumePoint(const ErodeOptions& o);

/// The options of a resumed run: the given ones, or without paths the checkpoint's; its
/// checkpoints go on into the folder it resumes from unless --checkpoint says otherwise.
ErodeOptions ResumedOptions(const ErodeOptions& given, const ResumePoint& resume);

/// The refusal before anything runs (UsageError) of a fresh run over an earlier run's
/// checkpoint (it would be lost).
void CheckCheckpointOptions(const ErodeOptions& o, const ResumePoint& resume);

/// Hands `frames` the time-lapse state of the run `resume` continues. A checkpoint without one
/// (its run wrote no frames: no --render, or a build without renders) leaves the writer fresh:
/// its frames begin at the resumed time, numbered from 0, as `say` tells.
void ResumeFrames(ErodeFrames& frames, const ResumePoint& resume, const MessageFn& say);

/// Removes the temporary files of checkpoint writes that a kill interrupted.
void RemoveStaleCheckpointTemps(const std::string& dir);
/// Removes the checkpoint of a finished run (and stale temporary files) from `dir`.
void RemoveCheckpoint(const std::string& dir);

}  // namespace strata
