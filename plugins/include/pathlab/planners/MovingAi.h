#pragma once
/// @file
/// Readers of the Moving AI Lab's grid benchmark files (https://movingai.com/benchmarks/formats.html): `.map`
/// maps into an OccupancyGrid, `.scen` scenario lists. Errors name the file and line (GridFileError).

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "pathlab/planners/Export.h"
#include "pathlab/planners/OccupancyGrid.h"

namespace pathlab::planners
{

/// A grid file that cannot be read: what is wrong, and where ("arena.map:7: row 3 has 48 cells, the header says 49").
class PATHLAB_PLANNERS_EXPORT GridFileError : public std::runtime_error
{
public:
    /// @p line 0: the file as a whole (it cannot be opened, or it ends too early).
    GridFileError(const std::string &file, int line, const std::string &message);
    ~GridFileError() override;
    GridFileError(const GridFileError &) = default;
    GridFileError &operator=(const GridFileError &) = default;

    const std::string &file() const
    {
        return file_;
    }

    int line() const
    {
        return line_;
    }

    /// The message without the location.
    const std::string &message() const
    {
        return message_;
    }

private:
    std::string file_;
    int line_;
    std::string message_;
};

namespace movingai
{

/// One query of a `.scen` file.
struct Scenario
{
    int bucket{0};
    std::string map;  ///< The map file named by the line (relative to the benchmark set).
    int mapWidth{0};
    int mapHeight{0};
    OccupancyGrid::Cell start;
    OccupancyGrid::Cell goal;
    double optimalLength{0.0};  ///< Octile length: 8-connected, diagonals √2, no corner cutting.
    int line{0};                ///< Line of the file it came from.
};

/// A `.map` file: `type octile`, `height H`, `width W`, `map`, then H rows of W characters, row y = 0 first.
/// `.`, `G` and `S` are free; `@`, `O`, `T` and `W` are blocked (the octile benchmarks' reading: water is not
/// passable from ordinary ground). Any other character, a missing or repeated header line, a row of the wrong
/// length, missing or extra rows are GridFileError, located. Cell size 1, origin 0: cell (x, y)'s centre is
/// (x + 0.5, y + 0.5).
PATHLAB_PLANNERS_EXPORT OccupancyGrid readMap(const std::string &path);
/// The same from a stream; @p name is the file name for messages.
PATHLAB_PLANNERS_EXPORT OccupancyGrid parseMap(std::istream &in, const std::string &name);

/// A `.scen` file: `version 1` (or `version 1.0`), then one tab-separated line per query: bucket, map, map width,
/// map height, start x, start y, goal x, goal y, optimal length. Empty lines are skipped; anything else that does not
/// parse is GridFileError, located.
PATHLAB_PLANNERS_EXPORT std::vector<Scenario> readScenarios(const std::string &path);
PATHLAB_PLANNERS_EXPORT std::vector<Scenario> parseScenarios(std::istream &in, const std::string &name);

/// Checks @p scenarios against @p grid: sizes as in the map, start and goal free cells of it. Throws GridFileError
/// naming @p scenarioFile and the line of the first query that does not fit.
PATHLAB_PLANNERS_EXPORT void checkScenarios(const std::vector<Scenario> &scenarios, const OccupancyGrid &grid,
                                            const std::string &scenarioFile);

}  // namespace movingai

}  // namespace pathlab::planners
