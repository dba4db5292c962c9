#pragma once
/// @file
/// Command-line checks shared by the bench programs that take options (soak, bench_astar_arm).

#include <cmath>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

namespace pathlab::bench
{

/// A whole, finite number in [least, most]. CLI::Range lets "nan" through and calls "5x" out of range; this
/// names what it wanted and what it got.
inline CLI::Validator numberIn(double least, double most)
{
    return CLI::Validator(
        [least, most](std::string &text) -> std::string
        {
            char *end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < least || v > most)
                return "expected a number in [" + CLI::detail::to_string(least) + ", " + CLI::detail::to_string(most) +
                       "], got '" + text + "'";
            return {};
        },
        "NUMBER");
}

}  // namespace pathlab::bench
