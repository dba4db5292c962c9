#include "pathlab/planners/MovingAi.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <sstream>
#include <system_error>

namespace pathlab::planners
{

namespace
{

std::string located(const std::string &file, int line, const std::string &message)
{
    return line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message;
}

/// The next line without its end (LF or CRLF); false at the end of the stream.
bool nextLine(std::istream &in, std::string &line, int &number)
{
    if (!std::getline(in, line))
        return false;
    ++number;
    if (!line.empty() && line.back() == '\r')
        line.pop_back();
    return true;
}

std::vector<std::string> words(const std::string &line)
{
    std::istringstream in(line);
    std::vector<std::string> out;
    std::string w;
    while (in >> w)
        out.push_back(w);
    return out;
}

bool parseInt(const std::string &text, int &value)
{
    const char *end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

bool parseDouble(const std::string &text, double &value)
{
    std::size_t used = 0;
    try
    {
        value = std::stod(text, &used);
    }
    catch (const std::exception &)
    {
        return false;
    }
    return used == text.size() && std::isfinite(value);
}

/// Whether a map character is passable (see readMap()); false with @p known false for a character no map uses.
bool passable(char c, bool &known)
{
    known = true;
    switch (c)
    {
        case '.':
        case 'G':
        case 'S':
            return true;
        case '@':
        case 'O':
        case 'T':
        case 'W':
            return false;
        default:
            known = false;
            return false;
    }
}

std::ifstream openOrThrow(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw GridFileError(path, 0, "cannot open the file");
    return in;
}

}  // namespace

GridFileError::GridFileError(const std::string &file, int line, const std::string &message)
  : std::runtime_error(located(file, line, message)), file_(file), line_(line), message_(message)
{
}

GridFileError::~GridFileError() = default;

namespace movingai
{

OccupancyGrid readMap(const std::string &path)
{
    std::ifstream in = openOrThrow(path);
    return parseMap(in, path);
}

OccupancyGrid parseMap(std::istream &in, const std::string &name)
{
    std::string line;
    int number = 0;
    int width = -1;
    int height = -1;
    bool sawType = false;
    for (;;)
    {
        if (!nextLine(in, line, number))
            throw GridFileError(name, 0, "the file ends before the 'map' line");
        const std::vector<std::string> w = words(line);
        if (w.empty())
            continue;
        if (w.size() == 1 && w[0] == "map")
            break;
        if (w.size() != 2)
            throw GridFileError(name, number,
                                "expected 'type octile', 'height H', 'width W' or 'map', got '" + line + "'");
        if (w[0] == "type")
        {
            if (sawType)
                throw GridFileError(name, number, "a second 'type' line");
            if (w[1] != "octile")
                throw GridFileError(name, number, "map type '" + w[1] + "': only 'octile' maps are read");
            sawType = true;
            continue;
        }
        int *field = w[0] == "height" ? &height : w[0] == "width" ? &width : nullptr;
        if (field == nullptr)
            throw GridFileError(name, number, "unknown header line '" + line + "'");
        if (*field != -1)
            throw GridFileError(name, number, "a second '" + w[0] + "' line");
        if (!parseInt(w[1], *field) || *field <= 0 || *field > (1 << 16))
            throw GridFileError(name, number, w[0] + " must be a whole number from 1 to 65536, got '" + w[1] + "'");
    }
    if (width == -1 || height == -1)
        throw GridFileError(name, number,
                            std::string("the header has no '") + (width == -1 ? "width" : "height") + "' line");
    OccupancyGrid grid(width, height);
    for (int y = 0; y < height; ++y)
    {
        if (!nextLine(in, line, number))
            throw GridFileError(name, 0,
                                "the file ends after " + std::to_string(y) + " of " + std::to_string(height) + " rows");
        if (static_cast<int>(line.size()) != width)
            throw GridFileError(name, number,
                                "row " + std::to_string(y) + " has " + std::to_string(line.size()) +
                                    " cells, the header says width " + std::to_string(width));
        for (int x = 0; x < width; ++x)
        {
            bool known = true;
            const bool free = passable(line[static_cast<std::size_t>(x)], known);
            if (!known)
                throw GridFileError(name, number,
                                    "unknown terrain '" + std::string(1, line[static_cast<std::size_t>(x)]) +
                                        "' in column " + std::to_string(x) + " (known: . G S free, @ O T W blocked)");
            grid.setBlocked({x, y, 0}, !free);
        }
    }
    while (nextLine(in, line, number))
        if (!words(line).empty())
            throw GridFileError(name, number, "more rows than the header's height " + std::to_string(height));
    return grid;
}

std::vector<Scenario> readScenarios(const std::string &path)
{
    std::ifstream in = openOrThrow(path);
    return parseScenarios(in, path);
}

std::vector<Scenario> parseScenarios(std::istream &in, const std::string &name)
{
    std::string line;
    int number = 0;
    if (!nextLine(in, line, number))
        throw GridFileError(name, 0, "the file is empty (expected 'version 1')");
    const std::vector<std::string> version = words(line);
    if (version.size() != 2 || version[0] != "version" || (version[1] != "1" && version[1] != "1.0"))
        throw GridFileError(name, number, "expected 'version 1', got '" + line + "'");
    std::vector<Scenario> out;
    while (nextLine(in, line, number))
    {
        const std::vector<std::string> f = words(line);
        if (f.empty())
            continue;
        if (f.size() != 9)
            throw GridFileError(name, number,
                                "expected 9 fields (bucket, map, width, height, start x, start y, goal x, goal y, "
                                "optimal length), got " +
                                    std::to_string(f.size()));
        Scenario s;
        s.map = f[1];
        s.line = number;
        const char *fieldNames[] = {"bucket", "map width", "map height", "start x", "start y", "goal x", "goal y"};
        int *ints[] = {&s.bucket, &s.mapWidth, &s.mapHeight, &s.start.x, &s.start.y, &s.goal.x, &s.goal.y};
        const std::size_t columns[] = {0, 2, 3, 4, 5, 6, 7};
        for (std::size_t i = 0; i < 7; ++i)
            if (!parseInt(f[columns[i]], *ints[i]) || *ints[i] < 0)
                throw GridFileError(name, number,
                                    std::string(fieldNames[i]) + " must be a whole number >= 0, got '" + f[columns[i]] +
                                        "'");
        if (!parseDouble(f[8], s.optimalLength) || s.optimalLength < 0.0)
            throw GridFileError(name, number, "optimal length must be a number >= 0, got '" + f[8] + "'");
        out.push_back(s);
    }
    return out;
}

void checkScenarios(const std::vector<Scenario> &scenarios, const OccupancyGrid &grid, const std::string &scenarioFile)
{
    for (const Scenario &s : scenarios)
    {
        if (s.mapWidth != grid.width() || s.mapHeight != grid.height())
            throw GridFileError(scenarioFile, s.line,
                                "the query is for a " + std::to_string(s.mapWidth) + "x" + std::to_string(s.mapHeight) +
                                    " map, the map is " + std::to_string(grid.width()) + "x" +
                                    std::to_string(grid.height()));
        for (const auto &[cell, what] : {std::pair{s.start, "start"}, std::pair{s.goal, "goal"}})
            if (grid.isBlocked(cell))
                throw GridFileError(scenarioFile, s.line,
                                    std::string(what) + " (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) +
                                        ") is " + (grid.contains(cell) ? "a blocked cell" : "outside the map"));
    }
}

}  // namespace movingai

}  // namespace pathlab::planners
