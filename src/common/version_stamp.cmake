# Writes OUTPUT from TEMPLATE with PROJECT_VERSION and STRATA_GIT_COMMIT, the git commit that
# SOURCE_DIR is checked out at (see version.h for the forms). The build runs this script every
# time (target strata_version_stamp), so a new commit or a new edit needs no re-run of cmake;
# configure_file rewrites OUTPUT only when its text changes, so an unchanged stamp recompiles
# nothing. Called with GIT_EXECUTABLE empty where git was not found.
set(STRATA_GIT_COMMIT "unknown")

# Runs git in SOURCE_DIR; `out` is its output, or empty when it failed.
function(strata_git out)
  execute_process(COMMAND "${GIT_EXECUTABLE}" ${ARGN} WORKING_DIRECTORY "${SOURCE_DIR}"
    OUTPUT_VARIABLE text RESULT_VARIABLE failed ERROR_QUIET)
  if(failed)
    set(text "")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

if(GIT_EXECUTABLE)
  strata_git(top rev-parse --show-toplevel)
  string(STRIP "${top}" top)
  file(REAL_PATH "${SOURCE_DIR}" source)
  # Only a checkout of SOURCE_DIR itself: a tarball unpacked inside another repository is not
  # that repository's commit.
  if(NOT top STREQUAL "")
    file(REAL_PATH "${top}" top)
  endif()
  if(top STREQUAL source)
    strata_git(commit rev-parse --short=12 HEAD)
    string(STRIP "${commit}" commit)
    # --binary: edits of binary files (golden images) change the hash too.
    strata_git(diff diff --no-ext-diff --no-color --binary HEAD --)
    if(NOT commit STREQUAL "")
      set(STRATA_GIT_COMMIT "${commit}")
    endif()
    if(NOT commit STREQUAL "" AND NOT diff STREQUAL "")
      string(SHA256 hash "${diff}")
      string(SUBSTRING "${hash}" 0 8 hash)
      string(APPEND STRATA_GIT_COMMIT "-dirty-${hash}")
    endif()
  endif()
endif()
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
