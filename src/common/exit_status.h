// The exit status of a strata program: what reaches main as an exception becomes one message on
// stderr and GDAL's exit codes (src/common/error.h).
#pragma once

#include <exception>
#include <iostream>

#include "src/common/error.h"

namespace strata {

/// Runs `body` (it returns the exit status) and maps what it throws: Interrupted prints
/// "PROGRAM: what" and returns 128 + the signal; UsageError "PROGRAM: what", kExitUsage; any
/// other exception "PROGRAM: error: what", kExitFailure.
template <class Body>
int ExitStatusOf(const char* program, Body&& body) {
    try {
        return body();
    } catch (const Interrupted& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return e.exitCode();
    } catch (const UsageError& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return kExitUsage;
    } catch (const std::exception& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        return kExitFailure;
    }
}

}  // namespace strata
