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

/// Input that is well-formed but with which the job cannot be done: a scene whose start or goal collides, an
/// output folder another comparison is using. `pathlab` exits 1 for it ("the job ran but failed"), not 3 (bad
/// input); the message still says what and where.
class JobFailed : public Error
{
public:
    using Error::Error;
};

/// Builds "file:line:column: field: what" (line and column 1-based; 0 leaves them out).
std::string formatLocation(const std::string &file, int line, int column, const std::string &field,
                           const std::string &what);

}  // namespace pathlab::core
