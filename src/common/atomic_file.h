// Atomic output files: write to a temporary name beside the target, then rename over it. The one
// writer every library uses (heightfields, PNGs, VDBs, CSVs, the sweep's tables).
#pragma once

#include <string>
#include <string_view>

namespace strata {

/// A temporary path in the target's directory (same extension, so format drivers that look at
/// it behave) that Commit() renames over the target. The temporary name holds the process id and
/// a per-process counter, so two writers of one target, in one process or in two, never share
/// it. Sidecar files written next to the temporary file and named after it (`tmp.png.aux.xml`,
/// `tmp.wld`, `tmp.hdr`) are renamed with it. Without Commit(), the destructor removes the
/// temporary file and its sidecars.
class AtomicOutput {
  public:
    /// Picks an unused temporary name; throws strata::Error(target) when the directory is missing.
    explicit AtomicOutput(std::string target);
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    /// Where the content is to be written.
    const std::string& TempPath() const { return temp_; }
    /// Where it ends up after Commit().
    const std::string& TargetPath() const { return target_; }
    /// Renames the temporary file (and its sidecars, before it) over the target.
    void Commit();

  private:
    std::string target_;
    std::string dir_;  ///< the target's directory ("." for a bare file name)
    std::string temp_;
    std::string tempStem_;    ///< temp file name without its extension
    std::string targetStem_;  ///< target file name without its extension
    bool committed_ = false;
};

/// Writes `bytes` to `path` through an AtomicOutput. Throws strata::Error(path) on failure.
void WriteFileAtomically(const std::string& path, std::string_view bytes);

/// Throws strata::Error(output) when `output` and `input` name the same file (an empty input,
/// or an output that does not exist yet, never does).
void RefuseToOverwriteInput(const std::string& output, const std::string& input);

}  // namespace strata
