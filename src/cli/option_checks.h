// Option checks the strata subcommands share, beside CLI11's CLI::Range and CLI::IsMember. A
// failed check is a CLI::ValidationError naming the option (exit code 2).
#pragma once

#include <CLI/CLI.hpp>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "src/common/error.h"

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

/// A memory size: bytes, or a number with K, M, G or T (binary: 1024^k; "1.5G", "512M").
/// Anything else, or 0, throws strata::UsageError naming `option`.
inline size_t ParseMemorySize(const std::string& text, const std::string& option) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [next, ec] = std::from_chars(text.data(), end, value);
    std::string unit(next, end);  // "", "B", or K, M, G, T with or without a trailing B
    for (char& c : unit) c = char(std::toupper(static_cast<unsigned char>(c)));
    if (unit.size() == 2 && unit[1] == 'B') unit.pop_back();
    if (unit == "B") unit.clear();
    const size_t power =
        unit.size() == 1 ? std::string("KMGT").find(unit[0]) + 1 : 0;  // npos + 1 = 0
    if (ec != std::errc() || (!unit.empty() && power == 0) || !(value > 0) || !std::isfinite(value))
        throw UsageError(option, "'" + text +
                                     "' is no memory size (bytes, or a number with K, M, G or "
                                     "T: 512M, 1.5G)");
    const double bytes = value * std::pow(1024.0, double(power));
    if (bytes < 1.0 || bytes > 9e18) throw UsageError(option, "'" + text + "' is out of range");
    return size_t(bytes);
}

/// `--device auto|cpu|cuda`, the backend of the particle core (ResolveBackend reads it).
inline CLI::Option* AddDeviceOption(CLI::App* sub, std::string& device) {
    return sub->add_option("--device", device, "Where the particle core runs")
        ->check(CLI::IsMember({"auto", "cpu", "cuda"}))
        ->capture_default_str();
}

}  // namespace strata::cli
