#include "TextHelpers.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <system_error>

namespace pathlab::core::detail
{

std::string trim(std::string_view s)
{
    std::size_t b = 0;
    std::size_t e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
        ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
        --e;
    return std::string(s.substr(b, e - b));
}

std::string lower(std::string s)
{
    for (char &c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string quote(std::string_view s)
{
    std::string out = "'";
    std::size_t n = 0;
    for (char c : s)
    {
        if (++n > 40)
        {
            out += "...";
            break;
        }
        if (c == '\n')
            out += "\\n";
        else if (static_cast<unsigned char>(c) < 0x20)
            out += '?';
        else
            out += c;
    }
    return out + "'";
}

std::size_t editDistance(const std::string &a, const std::string &b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string didYouMean(const std::string &word, const std::vector<std::string> &choices)
{
    const std::string w = lower(word);
    std::string best;
    std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
    for (const std::string &c : choices)
    {
        const std::size_t d = editDistance(w, lower(c));
        if (d < bestDistance)
        {
            bestDistance = d;
            best = c;
        }
    }
    const std::size_t allowed = w.size() <= 4 ? 1 : 2;
    if (!best.empty() && bestDistance <= allowed)
        return " (did you mean '" + best + "'?)";
    return {};
}

std::string joinChoices(const std::vector<std::string> &choices)
{
    std::string out;
    for (std::size_t i = 0; i < choices.size(); ++i)
    {
        if (i > 0)
            out += i + 1 == choices.size() ? " or " : ", ";
        out += choices[i];
    }
    return out;
}

std::optional<double> parseDouble(std::string_view text, bool *outOfRange)
{
    std::string_view s = text;
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    if (s.empty())
        return std::nullopt;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value, std::chars_format::general);
    if (ptr != s.data() + s.size())
        return std::nullopt;
    if (ec == std::errc::result_out_of_range)
    {
        if (outOfRange != nullptr)
            *outOfRange = true;
        return std::nullopt;
    }
    if (ec != std::errc())
        return std::nullopt;
    return value;
}

bool isNonFiniteWord(const std::string &s)
{
    std::string w = lower(s);
    if (!w.empty() && (w[0] == '+' || w[0] == '-'))
        w.erase(0, 1);
    return w == ".inf" || w == ".nan" || w == "inf" || w == "nan" || w == "infinity";
}

}  // namespace pathlab::core::detail
