// Option checks the strata subcommands share, beside CLI11's CLI::Range and CLI::IsMember. A
// failed check is a CLI::ValidationError naming the option (exit code 2).
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace strata::cli {

namespace detail {
/// A check of an option's numeric value: "Value TEXT <failure>" where `ok` is false. Text that
/// is no number passes here and fails CLI11's conversion with its own message.
inline CLI::Validator NumberCheck(bool (*ok)(long double), const std::string& failure,
                                  const std::string& description) {
    return CLI::Validator(
        [ok, failure](std::string& text) {
            long double value = 0;
            if (!CLI::detail::lexical_cast(text, value) || ok(value)) return std::string();
            return "Value " + text + " " + failure;
        },
        description);
}
}  // namespace detail

/// Refuses "nan". CLI11 parses it (strtold) and CLI::Range lets it through, since every
/// comparison with NaN is false: chain this after a Range on a floating-point option.
inline const CLI::Validator kNotNan =
    detail::NumberCheck([](long double v) { return !std::isnan(v); }, "is not a number", "");
/// > 0, NaN refused (CLI11 2.1's PositiveNumber prints its range as 0 to 1.8e308 in full).
inline const CLI::Validator kPositive =
    detail::NumberCheck([](long double v) { return v > 0; }, "must be > 0", "POSITIVE");
/// >= 0, NaN refused.
inline const CLI::Validator kNonNegative =
    detail::NumberCheck([](long double v) { return v >= 0; }, "must be >= 0", "NONNEGATIVE");

/// `--device auto|cpu|cuda`, the backend of the particle core (ResolveBackend reads it).
inline CLI::Option* AddDeviceOption(CLI::App* sub, std::string& device) {
    return sub->add_option("--device", device, "Where the particle core runs")
        ->check(CLI::IsMember({"auto", "cpu", "cuda"}))
        ->capture_default_str();
}

}  // namespace strata::cli
