// The fuzzed entry points: each feeds one input to a strata parser and returns, catching only
// strata::Error (and so UsageError). Any other exception escaping, a crash, a leak, undefined
// behaviour or a hang is a bug. libFuzzer drives them (libfuzzer_main.cpp, STRATA_FUZZ=ON) and
// the regular build replays the seed corpus and every kept regression (fuzz_replay_test.cpp).
#pragma once

#include <string>
#include <string_view>

namespace strata::fuzz {

/// The input is preset TOML: ParsePreset, then the effective config written and read back.
void FuzzPreset(std::string_view data);

/// Byte 0 picks a built-in preset; every following line is one `--set KEY=VALUE`; then the
/// effective config is written.
void FuzzOverride(std::string_view data);

/// A header (raw_fuzz.cpp) with the format, size and read settings, then the raw file's bytes.
void FuzzRaw(std::string_view data);

/// Byte 0, bit 1: put this build's version stamp in place of the file's; bit 0: then recompute
/// the trailing CRC-32; the rest is a checkpoint file (DecodeCheckpoint).
void FuzzCheckpoint(std::string_view data);
/// The checkpoint file FuzzCheckpoint decodes from `data` ("" for empty data).
std::string FuzzedCheckpointFile(std::string_view data);

/// A header (gdal_fuzz.cpp) with the read options and extension, then the raster file's bytes,
/// read through /vsimem/ by ReadHeightfield. Only in the full build (GDAL).
void FuzzGdal(std::string_view data);

}  // namespace strata::fuzz
