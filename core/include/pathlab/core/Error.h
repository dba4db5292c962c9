#pragma once
/// @file
/// The one exception type core throws. Its message names what went wrong and where
/// (`scene.yaml:12:5: obstacles[2].box.size: expected 3 positive numbers`).

#include <stdexcept>
#include <string>

namespace pathlab::core
{

/// Error with a user-facing, one-line message that says what and where.
class Error : public std::runtime_error
{
public:
    explicit Error(const std::string &message) : std::runtime_error(message) {}
};

/// Builds "file:line:column: field: what" (line and column 1-based; 0 leaves them out).
std::string formatLocation(const std::string &file, int line, int column, const std::string &field,
                           const std::string &what);

}  // namespace pathlab::core
