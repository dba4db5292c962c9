#pragma once
/// @file
/// A small streaming JSON writer for result files (no JSON library is among PathLab's dependencies).

#include <string>
#include <string_view>
#include <vector>

namespace pathlab::core
{

/// Writes compact, valid JSON; numbers are written in their shortest round-trip form, NaN and infinities become null.
class JsonWriter
{
public:
    JsonWriter &beginObject();
    JsonWriter &endObject();
    JsonWriter &beginArray();
    JsonWriter &endArray();
    /// Starts a member of the current object.
    JsonWriter &key(std::string_view name);
    JsonWriter &value(double number);
    JsonWriter &value(long long number);
    JsonWriter &value(int number)
    {
        return value(static_cast<long long>(number));
    }
    JsonWriter &value(unsigned long long number)
    {
        return value(static_cast<long long>(number));
    }
    JsonWriter &value(bool flag);
    JsonWriter &value(std::string_view text);
    JsonWriter &value(const char *text)
    {
        return value(std::string_view(text));
    }
    JsonWriter &null();
    /// An array of numbers.
    JsonWriter &array(const std::vector<double> &numbers);

    const std::string &str() const
    {
        return out_;
    }

private:
    void separate();
    std::string out_;
    std::vector<bool> first_;  ///< per open container: no element written yet
    bool afterKey_ = false;
};

/// JSON string literal for @p text, with quotes and escapes.
std::string jsonQuote(std::string_view text);

}  // namespace pathlab::core
