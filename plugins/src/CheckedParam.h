#pragma once
/// @file
/// OMPL parameters whose setters can refuse a value (private header): declareCheckedParam().
///
/// OMPL 1.5.2's ParamSet::setParam() returns what SpecificParam::setValue() returns, and that is false only when
/// the text does not convert, never because the setter refused the value: its setter type is std::function<void(T)>.
/// Its conversions are also loose or worse: "abc", "2" and "yes" all set a bool to true, "-1" sets an unsigned int
/// to 4294967295, "3.7" sets it to 3, and a double that does not convert ("1.5x", "nan") throws a
/// std::runtime_error out of setParam(). CheckedParam replaces it for PathLab's planners: the text must convert
/// exactly, and setParam() returns the setter's own bool, so a value the planner refuses comes back false with the
/// setting unchanged. getValue() formats as OMPL does, so values shown and round-tripped stay the same.

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>
#include <ompl/util/String.h>

namespace pathlab::planners
{

template <class T>
class CheckedParam final : public ompl::base::GenericParam
{
public:
    using Setter = std::function<bool(T)>;
    using Getter = std::function<T()>;

    CheckedParam(const std::string &name, Setter setter, Getter getter)
      : GenericParam(name), setter_(std::move(setter)), getter_(std::move(getter))
    {
    }

    bool setValue(const std::string &text) override
    {
        T value{};
        if (!parse(text, value))
        {
            OMPL_ERROR("Parameter '%s': '%s' is not %s", name_.c_str(), text.c_str(), kind());
            return false;
        }
        if (!setter_(value))
        {
            OMPL_ERROR("Parameter '%s': '%s' refused (range %s); the value stays '%s'", name_.c_str(), text.c_str(),
                       rangeSuggestion_.empty() ? "-" : rangeSuggestion_.c_str(), getValue().c_str());
            return false;
        }
        return true;
    }

    std::string getValue() const override
    {
        const T value = getter_();
        if constexpr (std::is_same_v<T, std::string>)
            return value;
        else if constexpr (std::is_floating_point_v<T>)
            return ompl::toString(value);
        else
            return std::to_string(value);
    }

private:
    static const char *kind()
    {
        if constexpr (std::is_same_v<T, bool>)
            return "a boolean (0, 1, true or false)";
        else if constexpr (std::is_floating_point_v<T>)
            return "a finite number";
        else if constexpr (std::is_unsigned_v<T>)
            return "a whole number >= 0";
        else if constexpr (std::is_integral_v<T>)
            return "a whole number";
        else
            return "a value";
    }

    static bool parse(const std::string &text, T &value)
    {
        if constexpr (std::is_same_v<T, std::string>)
        {
            value = text;
            return true;
        }
        else if constexpr (std::is_same_v<T, bool>)
        {
            if (text == "1" || text == "true")
                value = true;
            else if (text == "0" || text == "false")
                value = false;
            else
                return false;
            return true;
        }
        else if constexpr (std::is_floating_point_v<T>)
        {
            if (text.empty())
                return false;
            char *end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end != text.c_str() + text.size() || !std::isfinite(v))
                return false;
            value = static_cast<T>(v);
            return true;
        }
        else
        {
            // from_chars takes no '+' and, for unsigned types, no '-': exactly the digits or nothing.
            const char *last = text.data() + text.size();
            const auto [ptr, ec] = std::from_chars(text.data(), last, value);
            return ec == std::errc() && ptr == last && !text.empty();
        }
    }

    Setter setter_;
    Getter getter_;
};

/// Declares parameter @p name of @p planner in @p params with a bool-returning setter (false: the value is refused
/// and the setting unchanged), its getter and a range hint, as Planner::declareParam() does for void setters.
template <class T, class P, class SetArg>
void declareCheckedParam(ompl::base::ParamSet &params, const std::string &name, P *planner, bool (P::*set)(SetArg),
                         T (P::*get)() const, const std::string &rangeSuggestion)
{
    auto param = std::make_shared<CheckedParam<T>>(
        name, [planner, set](T value) { return (planner->*set)(value); }, [planner, get] { return (planner->*get)(); });
    param->setRangeSuggestion(rangeSuggestion);
    params.add(param);
}

}  // namespace pathlab::planners
