#pragma once
// Text helpers for core's readers and their messages: trimming, quoting a user's text, "did you mean" for near
// misses, and locale-free number parsing. Private to pathlab_core.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pathlab::core::detail
{

/// @p s without leading and trailing white space (std::isspace).
std::string trim(std::string_view s);

/// @p s in lower case (ASCII).
std::string lower(std::string s);

/// Shows a user's text in a message: quoted, control characters escaped, long text cut.
std::string quote(std::string_view s);

/// Levenshtein distance of @p a and @p b.
std::size_t editDistance(const std::string &a, const std::string &b);

/// " (did you mean 'x'?)" when @p word is a near miss of one of @p choices, else "".
std::string didYouMean(const std::string &word, const std::vector<std::string> &choices);

/// "a, b or c".
std::string joinChoices(const std::vector<std::string> &choices);

/// Parses a whole string as a decimal number (from_chars: no locale). nullopt when it is not one; sets
/// @p outOfRange when it is one too large or too small for a double.
std::optional<double> parseDouble(std::string_view text, bool *outOfRange = nullptr);

/// YAML's spellings of infinity and not-a-number (and the bare words from_chars would accept).
bool isNonFiniteWord(const std::string &s);

}  // namespace pathlab::core::detail
