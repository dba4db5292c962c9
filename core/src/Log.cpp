#include "pathlab/core/Log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

#include <ompl/util/Console.h>

#include "pathlab/core/Names.h"

namespace pathlab::core
{

namespace
{

std::mutex sinkMutex;
LogSink &sinkStorage()
{
    static LogSink sink = [](LogLevel level, const std::string &message)
    {
        // Messages carry names from files and OMPL's text about them: no terminal escape sequence gets through.
        std::fprintf(stderr, "%s: %s\n", logLevelName(level), terminalSafe(message, true).c_str());
    };
    return sink;
}
std::atomic<LogLevel> threshold{LogLevel::Warning};

ompl::msg::LogLevel toOmpl(LogLevel level)
{
    switch (level)
    {
        case LogLevel::Debug:
            return ompl::msg::LOG_DEBUG;
        case LogLevel::Info:
            return ompl::msg::LOG_INFO;
        case LogLevel::Warning:
            return ompl::msg::LOG_WARN;
        case LogLevel::Error:
            break;
    }
    return ompl::msg::LOG_ERROR;
}

class OmplForwarder : public ompl::msg::OutputHandler
{
public:
    void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
    {
        LogLevel ours = LogLevel::Error;
        switch (level)
        {
            case ompl::msg::LOG_DEV2:
            case ompl::msg::LOG_DEV1:
            case ompl::msg::LOG_DEBUG:
                ours = LogLevel::Debug;
                break;
            case ompl::msg::LOG_INFO:
                ours = LogLevel::Info;
                break;
            case ompl::msg::LOG_WARN:
                ours = LogLevel::Warning;
                break;
            default:
                break;
        }
        pathlab::core::log(ours, "ompl: " + text);
    }
};

}  // namespace

const char *logLevelName(LogLevel level)
{
    switch (level)
    {
        case LogLevel::Debug:
            return "debug";
        case LogLevel::Info:
            return "info";
        case LogLevel::Warning:
            return "warning";
        case LogLevel::Error:
            break;
    }
    return "error";
}

void setLogSink(LogSink sink)
{
    std::lock_guard<std::mutex> lock(sinkMutex);
    sinkStorage() = std::move(sink);
}

void setLogLevel(LogLevel level)
{
    threshold = level;
    ompl::msg::setLogLevel(toOmpl(level));
}

LogLevel logLevel()
{
    return threshold;
}

void log(LogLevel level, const std::string &message)
{
    if (level < threshold.load())
        return;
    std::lock_guard<std::mutex> lock(sinkMutex);
    if (sinkStorage())
        sinkStorage()(level, message);
}

void installOmplForwarding()
{
    static OmplForwarder forwarder;
    ompl::msg::useOutputHandler(&forwarder);
    ompl::msg::setLogLevel(toOmpl(threshold.load()));
}

}  // namespace pathlab::core
