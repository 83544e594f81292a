// This build's version stamp: CMake's project version and the git commit it was built from
// (src/common/version_stamp.cmake writes them at every build).
#pragma once

namespace strata {

/// The commit's first 12 hex digits; with uncommitted changes to tracked files, "-dirty-" and 8
/// hex digits of their diff's hash ("f83afdb1e2c3-dirty-0a1b2c3d"); "unknown" for a build
/// outside a git checkout (a source tarball) or without git.
const char* StrataCommit();

/// "PROJECT_VERSION (commit StrataCommit())", e.g. "0.1.0 (commit f83afdb1e2c3)": what
/// `strata --version` prints and checkpoints record.
const char* StrataVersion();

}  // namespace strata
