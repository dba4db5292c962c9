#include "SceneTextMerge.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <string_view>

namespace pathlab::core::detail
{

namespace
{

// The writer's key order (docs/scene-format.md); a new key goes after the last kept key that precedes it.
constexpr std::array<std::string_view, 10> kKeyOrder = {"name",      "description", "units", "robot",  "bounds",
                                                        "obstacles", "start",       "goal",  "bezier", "planning"};

std::size_t orderOf(std::string_view key)
{
    const auto it = std::find(kKeyOrder.begin(), kKeyOrder.end(), key);
    return static_cast<std::size_t>(it - kKeyOrder.begin());
}

std::vector<std::string> splitLines(const std::string &text)
{
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size())
    {
        const std::size_t end = text.find('\n', start);
        if (end == std::string::npos)
        {
            lines.push_back(text.substr(start) + "\n");
            break;
        }
        lines.push_back(text.substr(start, end + 1 - start));
        start = end + 1;
    }
    return lines;
}

// A blank line or a comment: belongs to whatever follows it.
bool isTrivia(const std::string &line)
{
    const std::size_t first = line.find_first_not_of(" \t\r\n");
    return first == std::string::npos || line[first] == '#';
}

// "key:" at column 0 (followed by a blank, a comment or the end of the line): a top-level key.
std::optional<std::string> topLevelKey(const std::string &line)
{
    if (line.empty() || !(std::isalpha(static_cast<unsigned char>(line[0])) || line[0] == '_'))
        return std::nullopt;
    std::size_t i = 0;
    while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '_'))
        ++i;
    const std::string key = line.substr(0, i);
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
        ++i;
    if (i >= line.size() || line[i] != ':')
        return std::nullopt;
    ++i;
    if (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])))
        return std::nullopt;
    return key;
}

// A part of the old text: the trivia lines above it, then its own lines.
struct Span
{
    std::string leading;
    std::string body;
};

struct SourceBlock
{
    std::string key;
    Span span;
    std::vector<std::string> lines;  ///< body lines (for splitting the obstacle list)
};

struct SourceText
{
    std::string header;  ///< comments (and directives) above the first key: always kept
    std::vector<SourceBlock> blocks;
    std::string footer;  ///< trivia after the last block
};

std::optional<SourceText> splitSource(const std::string &text)
{
    SourceText out;
    const std::vector<std::string> lines = splitLines(text);
    std::size_t i = 0;
    for (; i < lines.size() && !topLevelKey(lines[i]); ++i)
    {
        const std::string &l = lines[i];
        if (!isTrivia(l) && l.rfind("---", 0) != 0 && l.rfind('%', 0) != 0)
            return std::nullopt;  // content before the first key: not a layout this merge understands
        out.header += l;
    }
    std::string pending;  // trivia waiting for the block it precedes
    while (i < lines.size())
    {
        SourceBlock block;
        block.key = *topLevelKey(lines[i]);
        block.span.leading = std::move(pending);
        pending.clear();
        block.lines.push_back(lines[i++]);
        std::vector<std::string> trivia;
        for (; i < lines.size() && !topLevelKey(lines[i]); ++i)
        {
            if (isTrivia(lines[i]))
            {
                trivia.push_back(lines[i]);
                continue;
            }
            block.lines.insert(block.lines.end(), trivia.begin(), trivia.end());
            trivia.clear();
            block.lines.push_back(lines[i]);
        }
        for (const std::string &l : trivia)
            pending += l;
        for (const std::string &l : block.lines)
            block.span.body += l;
        out.blocks.push_back(std::move(block));
    }
    out.footer = pending;
    return out;
}

// A block-style obstacle list ("obstacles:" then "  - ..." entries, each with the trivia above it), or nothing.
struct ObstacleList
{
    std::string keyLine;
    std::string indent;
    std::vector<Span> entries;
};

std::optional<ObstacleList> splitObstacles(const SourceBlock &block)
{
    ObstacleList list;
    list.keyLine = block.lines.front();
    const std::size_t colon = list.keyLine.find(':');
    const std::size_t rest = list.keyLine.find_first_not_of(" \t\r\n", colon + 1);
    if (rest != std::string::npos && list.keyLine[rest] != '#')
        return std::nullopt;  // a flow list ("obstacles: [...]"): compared as one block
    std::string pending;
    bool haveIndent = false;
    for (std::size_t k = 1; k < block.lines.size(); ++k)
    {
        const std::string &l = block.lines[k];
        if (isTrivia(l))
        {
            pending += l;
            continue;
        }
        const std::size_t dash = l.find_first_not_of(' ');
        const bool entryStart = dash != std::string::npos && l.compare(dash, 2, "- ") == 0;
        if (!haveIndent)
        {
            if (!entryStart)
                return std::nullopt;
            list.indent = l.substr(0, dash);
            haveIndent = true;
        }
        if (entryStart && dash == list.indent.size())
        {
            list.entries.push_back({std::move(pending), l});
            pending.clear();
        }
        else if (dash != std::string::npos && dash > list.indent.size())
        {
            list.entries.back().body += pending + l;  // a continuation line of the current entry
            pending.clear();
        }
        else
            return std::nullopt;
    }
    if (!pending.empty())
        return std::nullopt;  // cannot happen: splitSource moved trailing trivia out of the block
    return list;
}

const EmittedBlock *findBlock(const EmittedScene &scene, const std::string &key)
{
    for (const EmittedBlock &b : scene.blocks)
        if (b.key == key)
            return &b;
    return nullptr;
}

// The obstacle list with every unchanged entry as it was written (an entry is reused once, its own position
// first), changed and new entries written fresh at the list's indentation; or nothing when it cannot be split.
std::optional<std::string> mergeObstacles(const SourceBlock &block, const EmittedScene &previous,
                                          const EmittedScene &next)
{
    const auto list = splitObstacles(block);
    if (!list || list->entries.size() != previous.obstacleEntries.size() || next.obstacleEntries.empty())
        return std::nullopt;
    std::string out = block.span.leading + list->keyLine;
    std::vector<bool> used(list->entries.size(), false);
    for (std::size_t j = 0; j < next.obstacleEntries.size(); ++j)
    {
        const std::string &entry = next.obstacleEntries[j];
        std::optional<std::size_t> match;
        if (j < used.size() && !used[j] && previous.obstacleEntries[j] == entry)
            match = j;
        for (std::size_t i = 0; !match && i < used.size(); ++i)
            if (!used[i] && previous.obstacleEntries[i] == entry)
                match = i;
        if (match)
        {
            used[*match] = true;
            out += list->entries[*match].leading + list->entries[*match].body;
            continue;
        }
        // Changed: written fresh, at the list's indentation, under the comments of the entry of that name.
        for (std::size_t i = 0; i < used.size(); ++i)
            if (!used[i] && previous.obstacleNames[i] == next.obstacleNames[j])
            {
                used[i] = true;
                out += list->entries[i].leading;
                break;
            }
        out += list->indent + entry.substr(entry.find("- "));
    }
    return out;
}

}  // namespace

std::string mergeSceneText(const std::string &previousText, const EmittedScene *previous, const EmittedScene &next)
{
    std::string fresh;
    for (const EmittedBlock &b : next.blocks)
        fresh += b.text;
    const std::optional<SourceText> source = splitSource(previousText);
    if (!source)
        return fresh;
    if (previous == nullptr)
        return source->header + fresh;

    std::vector<std::pair<std::string, std::string>> out;  // key, text
    for (const SourceBlock &block : source->blocks)
    {
        const EmittedBlock *now = findBlock(next, block.key);
        const EmittedBlock *before = findBlock(*previous, block.key);
        if (now == nullptr)
            continue;  // removed, with the comments above it
        if (before != nullptr && before->text == now->text)
            out.emplace_back(block.key, block.span.leading + block.span.body);
        else if (const auto merged = block.key == "obstacles" && before != nullptr ?
                                         mergeObstacles(block, *previous, next) :
                                         std::nullopt)
            out.emplace_back(block.key, *merged);
        else
            out.emplace_back(block.key, block.span.leading + now->text);
    }
    for (const EmittedBlock &b : next.blocks)
    {
        if (std::any_of(out.begin(), out.end(), [&](const auto &kv) { return kv.first == b.key; }))
            continue;
        auto at = out.begin();
        for (auto it = out.begin(); it != out.end(); ++it)
            if (orderOf(it->first) < orderOf(b.key))
                at = it + 1;
        out.insert(at, {b.key, b.text});
    }
    std::string text = source->header;
    for (const auto &kv : out)
        text += kv.second;
    return text + source->footer;
}

}  // namespace pathlab::core::detail
