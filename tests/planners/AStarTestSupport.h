#pragma once
/// @file
/// Problems with known answers for the A* tests and benchmark: Moving AI maps and scenarios, the paper's three
/// planar cases with exact (continuous) validity and motion checks, and a visibility-graph shortest path.
/// Header-only and free of GoogleTest, so bench/bench_astar.cpp uses the very same problems.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <queue>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace pathlab::test
{

namespace ob = ompl::base;

// ------------------------------------------------------------------------------------------------------------
// Geometry
// ------------------------------------------------------------------------------------------------------------

/// True when segment p0-p1 meets the closed box [lo, hi] (touching counts). Liang–Barsky clipping.
inline bool segmentMeetsBox(const Eigen::Vector2d &p0, const Eigen::Vector2d &p1, const Eigen::Vector2d &lo,
                            const Eigen::Vector2d &hi)
{
    double t0 = 0.0;
    double t1 = 1.0;
    const Eigen::Vector2d d = p1 - p0;
    auto clip = [&](double p, double q)
    {
        if (p == 0.0)
            return q >= 0.0;
        const double r = q / p;
        if (p < 0.0)
        {
            if (r > t1)
                return false;
            t0 = std::max(t0, r);
        }
        else
        {
            if (r < t0)
                return false;
            t1 = std::min(t1, r);
        }
        return true;
    };
    return clip(-d.x(), p0.x() - lo.x()) && clip(d.x(), hi.x() - p0.x()) && clip(-d.y(), p0.y() - lo.y()) &&
           clip(d.y(), hi.y() - p0.y());
}

/// A rectangle of any orientation: centre, unit axes, half extents.
struct OrientedRect
{
    Eigen::Vector2d centre;
    Eigen::Vector2d u;  // along the wall
    Eigen::Vector2d v;  // across it
    double halfLength{0.0};
    double halfWidth{0.0};

    Eigen::Vector2d local(const Eigen::Vector2d &p) const
    {
        const Eigen::Vector2d q = p - centre;
        return {q.dot(u), q.dot(v)};
    }

    /// Closed: the boundary is part of the obstacle.
    bool contains(const Eigen::Vector2d &p, double shrink = 0.0) const
    {
        const Eigen::Vector2d l = local(p);
        return std::abs(l.x()) <= halfLength - shrink && std::abs(l.y()) <= halfWidth - shrink;
    }

    /// Does segment a-b meet the rectangle shrunk by @p shrink (0: the closed rectangle)?
    bool meets(const Eigen::Vector2d &a, const Eigen::Vector2d &b, double shrink = 0.0) const
    {
        const Eigen::Vector2d e(halfLength - shrink, halfWidth - shrink);
        return segmentMeetsBox(local(a), local(b), -e, e);
    }

    std::vector<Eigen::Vector2d> corners() const
    {
        std::vector<Eigen::Vector2d> c;
        for (const double su : {-1.0, 1.0})
            for (const double sv : {-1.0, 1.0})
                c.push_back(centre + su * halfLength * u + sv * halfWidth * v);
        return c;
    }
};

// ------------------------------------------------------------------------------------------------------------
// The paper's planar A* cases (section 6)
// ------------------------------------------------------------------------------------------------------------

/// Walls are segments drawn this thick. Each becomes the rectangle of points within kWallThickness / 2 of
/// the segment measured across it, extended by kWallThickness / 2 beyond both end points (square caps), so
/// walls meeting at an end point (case 2) close the corner. PathLab's scene files use the same convention.
constexpr double kWallThickness = 2.0;

struct Wall
{
    Eigen::Vector2d a;
    Eigen::Vector2d b;
};

inline OrientedRect wallRect(const Wall &w, double thickness = kWallThickness)
{
    OrientedRect r;
    r.centre = 0.5 * (w.a + w.b);
    r.u = (w.b - w.a).normalized();
    r.v = Eigen::Vector2d(-r.u.y(), r.u.x());
    r.halfLength = 0.5 * (w.b - w.a).norm() + 0.5 * thickness;
    r.halfWidth = 0.5 * thickness;
    return r;
}

struct PlanarCase
{
    std::string name;
    std::vector<Wall> walls;
    Eigen::Vector2d start{0.0, 0.0};
    Eigen::Vector2d goal;
};

/// Bounds of the paper's planar cases: [0, 100]².
constexpr double kPlanarLow = 0.0;
constexpr double kPlanarHigh = 100.0;

inline std::vector<PlanarCase> paperCases()
{
    return {
        {"case1", {{{20, 40}, {40, 20}}, {{20, 50}, {60, 50}}}, {0, 0}, {70, 60}},
        {"case2", {{{20, 10}, {20, 50}}, {{20, 10}, {50, 10}}}, {0, 0}, {40, 30}},
        {"case3", {{{30, 60}, {50, 10}}}, {0, 0}, {60, 40}},
    };
}

inline Eigen::Vector2d xy(const ob::State *s)
{
    const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
    return {v->values[0], v->values[1]};
}

/// Point robot among walls: invalid inside a wall rectangle (closed) or outside the bounds.
class WallValidityChecker : public ob::StateValidityChecker
{
public:
    WallValidityChecker(ob::SpaceInformation *si, std::vector<OrientedRect> rects)
      : ob::StateValidityChecker(si), rects_(std::move(rects))
    {
    }

    bool isValid(const ob::State *s) const override
    {
        if (!si_->satisfiesBounds(s))
            return false;
        const Eigen::Vector2d p = xy(s);
        for (const OrientedRect &r : rects_)
            if (r.contains(p))
                return false;
        return true;
    }

    const std::vector<OrientedRect> &rects() const
    {
        return rects_;
    }

private:
    std::vector<OrientedRect> rects_;
};

/// Exact continuous motion check: the segment must not meet any closed wall rectangle (bounds are convex, so
/// valid end points keep the whole segment inside them).
class WallMotionValidator : public ob::MotionValidator
{
public:
    WallMotionValidator(ob::SpaceInformation *si, std::vector<OrientedRect> rects)
      : ob::MotionValidator(si), rects_(std::move(rects))
    {
    }

    bool checkMotion(const ob::State *s1, const ob::State *s2) const override
    {
        if (!si_->isValid(s2) || blocked(xy(s1), xy(s2)))
        {
            ++invalid_;
            return false;
        }
        ++valid_;
        return true;
    }

    bool checkMotion(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &lastValid) const override
    {
        if (checkMotion(s1, s2))
            return true;
        // Bisect for the last valid fraction; precise enough for PathSimplifier-style callers.
        double lo = 0.0;
        double hi = 1.0;
        ob::State *probe = si_->allocState();
        for (int i = 0; i < 40; ++i)
        {
            const double mid = 0.5 * (lo + hi);
            si_->getStateSpace()->interpolate(s1, s2, mid, probe);
            if (si_->isValid(probe) && !blocked(xy(s1), xy(probe)))
                lo = mid;
            else
                hi = mid;
        }
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
        lastValid.second = lo;
        si_->freeState(probe);
        return false;
    }

private:
    bool blocked(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
    {
        for (const OrientedRect &r : rects_)
            if (r.meets(a, b))
                return true;
        return false;
    }

    std::vector<OrientedRect> rects_;
};

struct PlanarProblem
{
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
    std::vector<OrientedRect> rects;  // the true walls (the checker's may be grown by a margin)
};

/// The paper's planar problem. With @p exactMotions the motion validator is WallMotionValidator; otherwise
/// OMPL's DiscreteMotionValidator at @p checkResolution (fraction of the space's extent), and the checker's walls
/// are grown by @p margin on every side: a discretely checked segment can clip a corner between two samples by
/// up to half the sampling step, so a margin above that keeps paths clear of the true walls (`rects`).
inline PlanarProblem makePlanarProblem(const PlanarCase &c, bool exactMotions = true, double checkResolution = 0.001,
                                       double margin = 0.0)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(kPlanarLow, kPlanarHigh);
    PlanarProblem p;
    p.si = std::make_shared<ob::SpaceInformation>(space);
    std::vector<OrientedRect> checked;
    for (const Wall &w : c.walls)
    {
        p.rects.push_back(wallRect(w));
        checked.push_back(p.rects.back());
        checked.back().halfLength += margin;
        checked.back().halfWidth += margin;
    }
    p.si->setStateValidityChecker(std::make_shared<WallValidityChecker>(p.si.get(), checked));
    if (exactMotions)
        p.si->setMotionValidator(std::make_shared<WallMotionValidator>(p.si.get(), checked));
    else
        p.si->setStateValidityCheckingResolution(checkResolution);
    p.si->setup();
    p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    ob::ScopedState<> start(space);
    start[0] = c.start.x();
    start[1] = c.start.y();
    ob::ScopedState<> goal(space);
    goal[0] = c.goal.x();
    goal[1] = c.goal.y();
    p.pdef->setStartAndGoalStates(start, goal);
    return p;
}

/// The paper's planar problem as PathLab sets it up for a point robot: OMPL's DiscreteMotionValidator at
/// PathLab's motion resolution (0.25 % of the bounds' diagonal: 0.354 units here) and the true walls, no margin.
inline PlanarProblem makePathLabPlanarProblem(const PlanarCase &c)
{
    return makePlanarProblem(c, false, 0.0025, 0.0);
}

/// PathLab's independent re-check (core's recheckPath()): every segment sampled at k / n, n = ⌈|ab| / step⌉,
/// step = the space's longest valid segment / @p subdivisions, each sample tested with @p exact (a validity
/// checker independent of the planner's). Returns "" when valid, else the first failing segment and fraction.
inline std::string recheckPath(const ob::SpaceInformationPtr &si, const std::vector<const ob::State *> &states,
                               const ob::StateValidityChecker &exact, int subdivisions = 10)
{
    if (states.empty())
        return "empty path";
    const double step = si->getStateSpace()->getLongestValidSegmentLength() / subdivisions;
    if (!exact.isValid(states.front()))
        return "start invalid";
    ob::State *probe = si->allocState();
    std::string failure;
    for (std::size_t s = 0; s + 1 < states.size() && failure.empty(); ++s)
    {
        const int n = std::max(1, static_cast<int>(std::ceil(si->distance(states[s], states[s + 1]) / step)));
        for (int k = 1; k <= n; ++k)
        {
            const double t = static_cast<double>(k) / n;
            si->getStateSpace()->interpolate(states[s], states[s + 1], t, probe);
            if (!exact.isValid(probe))
            {
                failure = "segment " + std::to_string(s) + " at t=" + std::to_string(t);
                break;
            }
        }
    }
    si->freeState(probe);
    return failure;
}

/// Shortest path length among the rectangles (interiors forbidden, boundaries allowed), by Dijkstra over the
/// visibility graph of start, goal and rectangle corners. This is the true shortest path for polygonal
/// obstacles; paths that must keep off the closed boundary can only approach it.
inline double visibilityGraphLength(const std::vector<OrientedRect> &rects, const Eigen::Vector2d &start,
                                    const Eigen::Vector2d &goal, std::vector<Eigen::Vector2d> *path = nullptr)
{
    constexpr double kShrink = 1e-9;  // "open" rectangles: segments may run along edges and through corners
    std::vector<Eigen::Vector2d> nodes{start, goal};
    for (const OrientedRect &r : rects)
        for (const Eigen::Vector2d &c : r.corners())
        {
            bool inside = c.x() < kPlanarLow || c.y() < kPlanarLow || c.x() > kPlanarHigh || c.y() > kPlanarHigh;
            for (const OrientedRect &o : rects)
                inside = inside || o.contains(c, kShrink);
            if (!inside)
                nodes.push_back(c);
        }
    auto visible = [&](const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        for (const OrientedRect &r : rects)
            if (r.meets(a, b, kShrink))
                return false;
        return true;
    };
    const std::size_t n = nodes.size();
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> parent(n, n);
    std::vector<bool> done(n, false);
    dist[0] = 0.0;
    for (std::size_t iter = 0; iter < n; ++iter)
    {
        std::size_t u = n;
        for (std::size_t i = 0; i < n; ++i)
            if (!done[i] && (u == n || dist[i] < dist[u]))
                u = i;
        if (u == n || !std::isfinite(dist[u]))
            break;
        done[u] = true;
        for (std::size_t v = 0; v < n; ++v)
            if (!done[v] && visible(nodes[u], nodes[v]))
            {
                const double d = dist[u] + (nodes[v] - nodes[u]).norm();
                if (d < dist[v])
                {
                    dist[v] = d;
                    parent[v] = u;
                }
            }
    }
    if (path != nullptr)
    {
        path->clear();
        for (std::size_t v = 1; v != n; v = parent[v])
            path->insert(path->begin(), nodes[v]);
    }
    return dist[1];
}

// ------------------------------------------------------------------------------------------------------------
// A 5-joint arm: a planar chain among discs
// ------------------------------------------------------------------------------------------------------------

/// Distance from point @p p to segment a-b.
inline double segmentPointDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p)
{
    const Eigen::Vector2d ab = b - a;
    const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

struct Disc
{
    Eigen::Vector2d centre;
    double radius{0.0};
};

/// A planar chain of five 0.2-long links from the origin, joints in [−π, π] (relative angles), among discs: a
/// configuration is valid when no link meets a disc (closed). The same dimension and motion resolution as
/// PathLab's Lab-Volt 5250 problems (0.005 rad of joint distance, OMPL's DiscreteMotionValidator).
class ChainValidityChecker : public ob::StateValidityChecker
{
public:
    static constexpr unsigned kLinks = 5;
    static constexpr double kLinkLength = 0.2;

    ChainValidityChecker(ob::SpaceInformation *si, std::vector<Disc> discs)
      : ob::StateValidityChecker(si), discs_(std::move(discs))
    {
    }
    using ob::StateValidityChecker::isValid;  // the overload below adds to OMPL's, it does not hide them

    static std::vector<Eigen::Vector2d> joints(const double *q)
    {
        std::vector<Eigen::Vector2d> j{Eigen::Vector2d::Zero()};
        double a = 0.0;
        for (unsigned i = 0; i < kLinks; ++i)
        {
            a += q[i];
            j.push_back(j.back() + kLinkLength * Eigen::Vector2d(std::cos(a), std::sin(a)));
        }
        return j;
    }

    bool isValid(const double *q) const
    {
        const std::vector<Eigen::Vector2d> j = joints(q);
        for (std::size_t i = 0; i + 1 < j.size(); ++i)
            for (const Disc &d : discs_)
                if (segmentPointDistance(j[i], j[i + 1], d.centre) <= d.radius)
                    return false;
        return true;
    }

    bool isValid(const ob::State *s) const override
    {
        return si_->satisfiesBounds(s) && isValid(s->as<ob::RealVectorStateSpace::StateType>()->values);
    }

private:
    std::vector<Disc> discs_;
};

/// Random chain problem @p seed (fixed generator): five discs of radius 0.06–0.12 at 0.35–0.9 from the base,
/// start and goal valid configurations whose tools are at least 0.8 apart and whose straight joint-space motion
/// collides (so the planner has to find a way around).
inline PlanarProblem makeChainProblem(unsigned int seed)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(ChainValidityChecker::kLinks);
    space->setBounds(-M_PI, M_PI);
    PlanarProblem p;
    p.si = std::make_shared<ob::SpaceInformation>(space);
    std::mt19937 gen(9000 + seed);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), dist(0.35, 0.9), rad(0.06, 0.12);
    std::vector<Disc> discs;
    for (int i = 0; i < 5; ++i)
    {
        const double a = angle(gen);
        const double d = dist(gen);
        discs.push_back({Eigen::Vector2d(d * std::cos(a), d * std::sin(a)), rad(gen)});
    }
    auto checker = std::make_shared<ChainValidityChecker>(p.si.get(), discs);
    p.si->setStateValidityChecker(checker);
    p.si->setStateValidityCheckingResolution(0.005 / space->getMaximumExtent());
    p.si->setup();
    auto sample = [&]
    {
        for (;;)
        {
            std::vector<double> q(ChainValidityChecker::kLinks);
            for (unsigned i = 0; i < q.size(); ++i)
                q[i] = angle(gen) * (i == 0 ? 1.0 : 0.5);
            if (checker->isValid(q.data()))
                return q;
        }
    };
    auto toolDistance = [](const std::vector<double> &a, const std::vector<double> &b)
    {
        return (ChainValidityChecker::joints(a.data()).back() - ChainValidityChecker::joints(b.data()).back()).norm();
    };
    ob::ScopedState<> start(space);
    ob::ScopedState<> goal(space);
    for (;;)
    {
        const std::vector<double> a = sample();
        const std::vector<double> b = sample();
        if (toolDistance(a, b) < 0.8)
            continue;
        start = a;
        goal = b;
        if (!p.si->checkMotion(start.get(), goal.get()))
            break;
    }
    p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    p.pdef->setStartAndGoalStates(start, goal);
    return p;
}

// ------------------------------------------------------------------------------------------------------------
// Moving AI maps (https://movingai.com/benchmarks/formats.html)
// ------------------------------------------------------------------------------------------------------------

struct GridMap
{
    int width{0};
    int height{0};
    std::vector<std::uint8_t> blocked;  // row-major, y * width + x

    bool isBlocked(int x, int y) const
    {
        return x < 0 || y < 0 || x >= width || y >= height || blocked[static_cast<std::size_t>(y) * width + x] != 0;
    }
};

/// Reads a `.map` file: `type octile`, `height H`, `width W`, `map`, then H rows of W characters. `.`, `G` and
/// `S` are passable; `@`, `O`, `T`, `W` (and anything else) are blocked.
inline GridMap readMovingAiMap(const std::string &file)
{
    std::ifstream in(file);
    if (!in)
        throw std::runtime_error("cannot open " + file);
    GridMap m;
    std::string word;
    while (in >> word && word != "map")
    {
        if (word == "height")
            in >> m.height;
        else if (word == "width")
            in >> m.width;
        else if (word == "type")
            in >> word;
    }
    if (word != "map" || m.width <= 0 || m.height <= 0)
        throw std::runtime_error(file + ": bad header");
    m.blocked.assign(static_cast<std::size_t>(m.width) * m.height, 1);
    std::string row;
    std::getline(in, row);  // end of the "map" line
    for (int y = 0; y < m.height; ++y)
    {
        if (!std::getline(in, row))
            throw std::runtime_error(file + ": missing rows");
        if (!row.empty() && row.back() == '\r')
            row.pop_back();
        if (static_cast<int>(row.size()) < m.width)
            throw std::runtime_error(file + ": short row " + std::to_string(y));
        for (int x = 0; x < m.width; ++x)
        {
            const char c = row[x];
            m.blocked[static_cast<std::size_t>(y) * m.width + x] = (c == '.' || c == 'G' || c == 'S') ? 0 : 1;
        }
    }
    return m;
}

struct Scenario
{
    int bucket{0};
    std::string map;
    int width{0};
    int height{0};
    int startX{0};
    int startY{0};
    int goalX{0};
    int goalY{0};
    double optimalLength{0.0};
};

/// Reads a `.scen` file: `version 1`, then tab-separated bucket, map, width, height, start x, start y, goal x,
/// goal y, optimal length.
inline std::vector<Scenario> readMovingAiScenarios(const std::string &file)
{
    std::ifstream in(file);
    if (!in)
        throw std::runtime_error("cannot open " + file);
    std::string line;
    std::getline(in, line);
    if (line.rfind("version", 0) != 0)
        throw std::runtime_error(file + ": missing version line");
    std::vector<Scenario> out;
    while (std::getline(in, line))
    {
        if (line.empty() || line == "\r")
            continue;
        std::istringstream fields(line);
        Scenario s;
        if (!(fields >> s.bucket >> s.map >> s.width >> s.height >> s.startX >> s.startY >> s.goalX >> s.goalY >>
              s.optimalLength))
            throw std::runtime_error(file + ": bad line '" + line + "'");
        out.push_back(s);
    }
    return out;
}

/// A grid as an OMPL problem: cell (x, y) is the closed square [x, x+1] × [y, y+1]; a point is invalid when
/// it lies in a blocked square (boundary included) or outside the map.
class GridValidityChecker : public ob::StateValidityChecker
{
public:
    GridValidityChecker(ob::SpaceInformation *si, std::shared_ptr<const GridMap> map)
      : ob::StateValidityChecker(si), map_(std::move(map))
    {
    }

    bool isValid(const ob::State *s) const override
    {
        const Eigen::Vector2d p = xy(s);
        if (p.x() < 0.0 || p.y() < 0.0 || p.x() > map_->width || p.y() > map_->height)
            return false;
        const int fx = static_cast<int>(std::floor(p.x()));
        const int fy = static_cast<int>(std::floor(p.y()));
        for (int y = fy - 1; y <= fy; ++y)
            for (int x = fx - 1; x <= fx; ++x)
                if (p.x() >= x && p.x() <= x + 1 && p.y() >= y && p.y() <= y + 1 && map_->isBlocked(x, y))
                    return false;
        return true;
    }

private:
    std::shared_ptr<const GridMap> map_;
};

/// Exact motion check on a grid: the segment must not meet any blocked closed square. A diagonal move between
/// cell centres passes through the shared corner, so it is valid exactly when both side cells are free — the
/// Moving AI "no corner cutting" rule falls out of the geometry.
class GridMotionValidator : public ob::MotionValidator
{
public:
    GridMotionValidator(ob::SpaceInformation *si, std::shared_ptr<const GridMap> map)
      : ob::MotionValidator(si), map_(std::move(map))
    {
    }

    bool checkMotion(const ob::State *s1, const ob::State *s2) const override
    {
        if (!si_->isValid(s2) || blocked(xy(s1), xy(s2)))
        {
            ++invalid_;
            return false;
        }
        ++valid_;
        return true;
    }

    bool checkMotion(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &lastValid) const override
    {
        if (checkMotion(s1, s2))
            return true;
        if (lastValid.first != nullptr)
            si_->copyState(lastValid.first, s1);
        lastValid.second = 0.0;
        return false;
    }

private:
    bool blocked(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
    {
        const int x0 = static_cast<int>(std::floor(std::min(a.x(), b.x()))) - 1;
        const int x1 = static_cast<int>(std::floor(std::max(a.x(), b.x())));
        const int y0 = static_cast<int>(std::floor(std::min(a.y(), b.y()))) - 1;
        const int y1 = static_cast<int>(std::floor(std::max(a.y(), b.y())));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                if (map_->isBlocked(x, y) &&
                    segmentMeetsBox(a, b, Eigen::Vector2d(x, y), Eigen::Vector2d(x + 1, y + 1)))
                    return true;
        return false;
    }

    std::shared_ptr<const GridMap> map_;
};

/// The grid as an OMPL problem over RealVectorStateSpace(2) with bounds [0, W] × [0, H].
inline ob::SpaceInformationPtr makeGridSpaceInformation(const std::shared_ptr<const GridMap> &map)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, 0.0);
    bounds.setHigh(0, map->width);
    bounds.setLow(1, 0.0);
    bounds.setHigh(1, map->height);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<GridValidityChecker>(si.get(), map));
    si->setMotionValidator(std::make_shared<GridMotionValidator>(si.get(), map));
    si->setup();
    return si;
}

/// Problem from cell centre to cell centre.
inline ob::ProblemDefinitionPtr makeGridProblem(const ob::SpaceInformationPtr &si, int sx, int sy, int gx, int gy)
{
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si->getStateSpace());
    start[0] = sx + 0.5;
    start[1] = sy + 0.5;
    ob::ScopedState<> goal(si->getStateSpace());
    goal[0] = gx + 0.5;
    goal[1] = gy + 0.5;
    pdef->setStartAndGoalStates(start, goal);
    return pdef;
}

}  // namespace pathlab::test
