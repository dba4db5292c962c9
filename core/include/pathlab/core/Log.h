#pragma once
/// @file
/// PathLab's one logging facade. OMPL's messages are forwarded into it (installOmplForwarding), so the CLI
/// prints them and the GUI shows them in its log dock through the same sink.

#include <functional>
#include <string>

namespace pathlab::core
{

enum class LogLevel
{
    Debug,
    Info,
    Warning,
    Error
};

/// Receives every message at or above the threshold. Must be thread-safe (planners log from their threads).
using LogSink = std::function<void(LogLevel level, const std::string &message)>;

/// Replaces the sink (default: plain lines on stderr). Thread-safe.
void setLogSink(LogSink sink);
/// Messages below @p level are dropped (default Warning).
void setLogLevel(LogLevel level);
LogLevel logLevel();
void log(LogLevel level, const std::string &message);

/// Routes OMPL's console output (ompl::msg) into this facade, keeping OMPL's level in step with ours.
void installOmplForwarding();

const char *logLevelName(LogLevel level);

}  // namespace pathlab::core
