#include "YamlDocument.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string_view>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "../TextHelpers.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::core::detail
{

int lineOf(const YAML::Mark &m)
{
    return m.line >= 0 ? m.line + 1 : 0;
}
int columnOf(const YAML::Mark &m)
{
    return m.column >= 0 ? m.column + 1 : 0;
}

namespace
{

/// Refuses deeply nested flow collections before yaml-cpp recurses into them; cheap and exact enough
/// (quotes and comments are skipped).
void checkNesting(const std::string &text, const std::string &source)
{
    int depth = 0;
    int line = 1;
    int column = 0;
    char quote = 0;
    bool comment = false;
    char previous = '\n';
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        const char c = text[i];
        ++column;
        if (c == '\n')
        {
            ++line;
            column = 0;
            comment = false;
            previous = c;
            continue;
        }
        if (comment)
            continue;
        if (quote != 0)
        {
            if (quote == '"' && c == '\\')
            {
                ++i;
                ++column;
            }
            else if (c == quote)
                quote = 0;
            previous = c;
            continue;
        }
        if (c == '#' && std::isspace(static_cast<unsigned char>(previous)))
            comment = true;
        else if (c == '"' || c == '\'')
        {
            // A quote opens a quoted scalar only where a scalar can start.
            if (std::isspace(static_cast<unsigned char>(previous)) || previous == '[' || previous == '{' ||
                previous == ',' || previous == ':')
                quote = c;
        }
        else if (c == '[' || c == '{')
        {
            if (++depth > kMaxSceneNesting)
                throw Error(
                    formatLocation(source, line, column, "",
                                   "nesting deeper than " + std::to_string(kMaxSceneNesting) + " levels; refused"));
        }
        else if ((c == ']' || c == '}') && depth > 0)
            --depth;
        previous = c;
    }
}

/// Counts documents without building nodes (and marks where each starts).
class DocumentCounter : public YAML::EventHandler
{
public:
    std::vector<YAML::Mark> starts;
    void OnDocumentStart(const YAML::Mark &mark) override
    {
        starts.push_back(mark);
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark &, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark &, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark &, const std::string &, YAML::anchor_t, const std::string &) override {}
    void OnSequenceStart(const YAML::Mark &, const std::string &, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark &, const std::string &, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
};

/// The one YAML document of a scene file. Not YAML::LoadAll: in yaml-cpp 0.7 a stray token such as a
/// top-level ',' makes every further document call "succeed" without consuming input, so LoadAll loops
/// until memory runs out (jbeder/yaml-cpp#1040, fixed upstream after 0.8 by #1319). Here at most three
/// documents are looked at, and a document that starts where the previous one did is that bug's signature.
YAML::Node loadSingleDocument(const std::string &text, const std::string &source)
{
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    for (int i = 0; i < 3 && parser.HandleNextDocument(counter); ++i)
    {
    }
    const std::vector<YAML::Mark> &starts = counter.starts;
    for (std::size_t i = 1; i < starts.size(); ++i)
        if (starts[i].pos == starts[i - 1].pos)
        {
            const auto pos = static_cast<std::size_t>(std::max(0, starts[i].pos));
            const std::string what =
                pos < text.size() ? " " + quote(std::string_view(text).substr(pos, 1)) : std::string();
            throw Error(
                formatLocation(source, lineOf(starts[i]), columnOf(starts[i]), "", "invalid YAML: unexpected" + what));
        }
    if (starts.size() > 1)
        throw Error(
            formatLocation(source, lineOf(starts[1]), columnOf(starts[1]), "",
                           "expected one YAML document, found " + std::string(starts.size() > 2 ? "more" : "2")));
    return YAML::Load(text);
}

}  // namespace

YAML::Node loadYamlDocument(const std::string &text, const std::string &source)
{
    checkNesting(text, source);
    try
    {
        return loadSingleDocument(text, source);
    }
    catch (const YAML::DeepRecursion &e)
    {
        throw Error(formatLocation(source, lineOf(e.mark), columnOf(e.mark), "",
                                   "nesting deeper than " + std::to_string(e.depth()) + " levels; refused"));
    }
    catch (const YAML::Exception &e)  // ParserException and the rest
    {
        throw Error(formatLocation(source, lineOf(e.mark), columnOf(e.mark), "", "invalid YAML: " + e.msg));
    }
}

}  // namespace pathlab::core::detail
