// Bezier vs OMPL's RRT-Connect on the paper's planar A* layouts, random cluttered 2D/3D scenes and simulated
// arm scenes (a planar 5-link chain among discs); and the paper's three Bézier cases (Tables 1–3).
//
// Every iteration is one solve() after clear(), timed with a timedPlannerTerminationCondition (no
// solve(double), which adds a thread). Counters: median and 90th percentile solve time, success rate,
// validity checks per solve (time scales with them once checks cost what FCL costs), states per path.
// A summary table (median Bezier / median RRTConnect per problem) is printed at the end.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <time.h>

#include <benchmark/benchmark.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "../tests/planners/FiveLinkChain.h"
#include "pathlab/planners/Bezier.h"
#include "pathlab/planners/BezierPaper.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using pathlab::planners::Bezier;
using pathlab::planners::BezierPaper;

namespace
{

const bool kSeeded = (ompl::RNG::setSeed(7), true);

/// Counts checks and delegates to a plain predicate on the state's values.
class CountingChecker : public ob::StateValidityChecker
{
public:
    CountingChecker(const ob::SpaceInformationPtr &si, std::function<bool(const double *)> free, double costUs)
      : ob::StateValidityChecker(si), free_(std::move(free)), costUs_(costUs)
    {
    }
    bool isValid(const ob::State *state) const override
    {
        count_.fetch_add(1, std::memory_order_relaxed);
        if (costUs_ > 0.0)
        {
            // Synthetic cost, to see the planners as they behave when a check costs what FCL's arm checks do.
            const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(costUs_);
            while (std::chrono::steady_clock::now() < until)
            {
            }
        }
        return free_(state->as<ob::RealVectorStateSpace::StateType>()->values);
    }
    std::uint64_t count() const
    {
        return count_.load();
    }

private:
    std::function<bool(const double *)> free_;
    double costUs_;
    mutable std::atomic<std::uint64_t> count_{0};
};

struct Scene
{
    std::string name;
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
    std::shared_ptr<CountingChecker> checker;
    std::vector<Eigen::VectorXd> controlPoints;  // paper's Bézier cases
};

Scene makeScene(std::string name, unsigned int dim, const Eigen::VectorXd &lo, const Eigen::VectorXd &hi,
                std::function<bool(const double *)> free, const Eigen::VectorXd &start, const Eigen::VectorXd &goal,
                double resolution, double costUs = 0.0)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
    ob::RealVectorBounds bounds(dim);
    for (unsigned int i = 0; i < dim; ++i)
    {
        bounds.setLow(i, lo[i]);
        bounds.setHigh(i, hi[i]);
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checker = std::make_shared<CountingChecker>(si, std::move(free), costUs);
    si->setStateValidityChecker(checker);
    si->setStateValidityCheckingResolution(resolution);
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> s(space), g(space);
    for (unsigned int i = 0; i < dim; ++i)
    {
        s[i] = start[i];
        g[i] = goal[i];
    }
    pdef->setStartAndGoalStates(s, g);
    return {std::move(name), si, pdef, checker, {}};
}

double segmentDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p)
{
    const Eigen::Vector2d ab = b - a;
    const double t = std::min(1.0, std::max(0.0, (p - a).dot(ab) / ab.squaredNorm()));
    return (a + t * ab - p).norm();
}

/// The paper's A* layouts: start (0, 0), bounds [0, 100]², walls 2 units thick (capsules of radius 1).
Scene paperLayout(int c)
{
    struct Wall
    {
        Eigen::Vector2d a, b;
    };
    std::vector<Wall> walls;
    Eigen::Vector2d goal;
    if (c == 1)
    {
        walls = {{{20, 40}, {40, 20}}, {{20, 50}, {60, 50}}};
        goal = {70, 60};
    }
    else if (c == 2)
    {
        walls = {{{20, 10}, {20, 50}}, {{20, 10}, {50, 10}}};
        goal = {40, 30};
    }
    else
    {
        walls = {{{30, 60}, {50, 10}}};
        goal = {60, 40};
    }
    auto free = [walls](const double *q)
    {
        const Eigen::Vector2d p(q[0], q[1]);
        for (const auto &w : walls)
            if (segmentDistance(w.a, w.b, p) < 1.0)
                return false;
        return true;
    };
    return makeScene("astar_case" + std::to_string(c), 2, Eigen::Vector2d(0, 0), Eigen::Vector2d(100, 100), free,
                     Eigen::Vector2d(0, 0), goal, 0.005);
}

/// Random spheres and boxes in the unit square/cube (the planner test's generator).
Scene clutter(unsigned int seed)
{
    std::mt19937 gen(1000 + seed);
    const unsigned int dim = seed % 2 == 0 ? 2 : 3;
    std::uniform_real_distribution<double> where(0.1, 0.9), radius(0.04, 0.12), half(0.03, 0.1), corner(0.0, 0.15);
    struct Obstacle
    {
        bool sphere;
        Eigen::VectorXd c, h;
        double r;
    };
    std::vector<Obstacle> obstacles;
    const int count = dim == 2 ? 12 : 18;
    for (int i = 0; i < count; ++i)
    {
        Eigen::VectorXd c(dim), h(dim);
        for (unsigned int k = 0; k < dim; ++k)
            c[k] = where(gen);
        if (i % 2 == 0)
            obstacles.push_back({true, c, h, radius(gen)});
        else
        {
            for (unsigned int k = 0; k < dim; ++k)
                h[k] = half(gen);
            obstacles.push_back({false, c, h, 0.0});
        }
    }
    auto freeWithMargin = [obstacles, dim](const double *q, double margin)
    {
        const Eigen::Map<const Eigen::VectorXd> p(q, dim);
        for (const auto &o : obstacles)
        {
            if (o.sphere && (p - o.c).norm() < o.r + margin)
                return false;
            if (!o.sphere && ((p - o.c).cwiseAbs().array() < o.h.array() + margin).all())
                return false;
        }
        return true;
    };
    auto point = [&](bool nearOrigin)
    {
        for (;;)
        {
            Eigen::VectorXd q(dim);
            for (unsigned int k = 0; k < dim; ++k)
                q[k] = nearOrigin ? corner(gen) : 1.0 - corner(gen);
            if (freeWithMargin(q.data(), 0.01))
                return q;
        }
    };
    const Eigen::VectorXd start = point(true);
    const Eigen::VectorXd goal = point(false);
    return makeScene(
        "clutter" + std::to_string(dim) + "d_s" + std::to_string(seed), dim, Eigen::VectorXd::Zero(dim),
        Eigen::VectorXd::Ones(dim), [freeWithMargin](const double *q) { return freeWithMargin(q, 0.0); }, start, goal,
        0.005);
}

/// A planar 5-link chain (links 0.2) among discs; joints in [−π, π]. Random discs and random valid start and
/// goal configurations with the tools far apart, from a fixed seed (the tests' chain, FiveLinkChain.h).
Scene arm(unsigned int seed, double costUs)
{
    const pathlab::test::ChainProblem chain = pathlab::test::chainProblem(seed);
    const Eigen::VectorXd lo = Eigen::VectorXd::Constant(5, -M_PI);
    const Eigen::VectorXd hi = Eigen::VectorXd::Constant(5, M_PI);
    std::string name = "arm5_s" + std::to_string(seed) + (costUs > 0.0 ? "_5us" : "");
    return makeScene(std::move(name), 5, lo, hi, chain.free, chain.start, chain.goal, 0.005, costUs);
}

/// Tables 1–3 (mm) as curves in free R³ [0, 500]³: the paper's own method, evaluation only.
Scene paperCurve(int c)
{
    std::vector<Eigen::VectorXd> cp;
    if (c == 1)
        cp = {Eigen::Vector3d(262.5, 80, 130), Eigen::Vector3d(302.5, 180, 180), Eigen::Vector3d(162.5, 230, 130),
              Eigen::Vector3d(362.5, 280, 280)};
    else if (c == 2)
        cp = {Eigen::Vector3d(180, 80, 130), Eigen::Vector3d(180, 230, 330), Eigen::Vector3d(330, 280, 230),
              Eigen::Vector3d(330, 330, 430), Eigen::Vector3d(180, 380, 430)};
    else
        cp = {Eigen::Vector3d(330, 80, 110),  Eigen::Vector3d(80, 130, 230),  Eigen::Vector3d(230, 230, 330),
              Eigen::Vector3d(330, 280, 380), Eigen::Vector3d(130, 330, 280), Eigen::Vector3d(230, 380, 255)};
    Scene s = makeScene(
        "paper_curve" + std::to_string(c), 3, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(500),
        [](const double *) { return true; }, cp.front(), cp.back(), 0.01);
    s.controlPoints = cp;
    return s;
}

/// CPU time of this thread: unlike wall time it does not count the time the solve was descheduled, which
/// on a shared machine otherwise dominates the tail.
double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Result
{
    double medianUs = 0, p90Us = 0, wallMedianUs = 0, success = 0, checks = 0;
};
std::map<std::string, std::map<std::string, Result>> gResults;  // problem → planner → result

void run(benchmark::State &state, const Scene *scene, const std::string &plannerName, unsigned int substeps,
         bool lazy = true)
{
    ob::PlannerPtr planner;
    const bool smooth = plannerName == "RRTConnect+smooth";
    if (plannerName == "RRTConnect" || smooth)
        planner = std::make_shared<og::RRTConnect>(scene->si);
    else if (!scene->controlPoints.empty())
    {
        // The paper's cases: its own curve, evaluated (the row is still labelled Bezier in the summary).
        auto paper = std::make_shared<BezierPaper>(scene->si);
        paper->setControlPoints(scene->controlPoints);
        paper->setCheckSubsteps(substeps);
        planner = paper;
    }
    else
    {
        auto bezier = std::make_shared<Bezier>(scene->si);
        bezier->setCheckSubsteps(substeps);
        bezier->setLazySearch(lazy);
        planner = bezier;
    }
    planner->setProblemDefinition(scene->pdef);
    planner->setup();
    std::vector<double> times;
    std::vector<double> wall;
    double ok = 0;
    double checks = 0;
    double states = 0;
    double shaping = 0, search = 0, shortcut = 0, fit = 0, single = 0;
    for (auto _ : state)
    {
        planner->clear();
        scene->pdef->clearSolutionPaths();
        const std::uint64_t before = scene->checker->count();
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = threadCpuSeconds();
        ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(2.0));
        if (smooth && status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            // What an OMPL user does for a smooth executable path: OMPL's simplifier (shortcuts, B-spline
            // smoothing), densify to the validity resolution, check.
            auto path = std::static_pointer_cast<og::PathGeometric>(scene->pdef->getSolutionPath());
            og::PathSimplifier(scene->si).simplify(*path, ob::timedPlannerTerminationCondition(1.0));
            path->interpolate();
            if (!path->check())
                status = ob::PlannerStatus::ABORT;
        }
        const double cpu = threadCpuSeconds() - c0;
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        state.SetIterationTime(dt);
        times.push_back(cpu * 1e6);
        wall.push_back(dt * 1e6);
        checks += static_cast<double>(scene->checker->count() - before);
        if (auto *b = dynamic_cast<Bezier *>(planner.get()))
        {
            const auto &st = b->lastStats();
            shaping += st.shapingSeconds;
            search += st.searchSeconds;
            shortcut += st.shortcutSeconds;
            fit += st.fitSeconds;
            single += st.method == pathlab::planners::BezierMethod::SingleCurve ? 1 : 0;
        }
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            ok += 1;
            states += static_cast<double>(
                std::static_pointer_cast<og::PathGeometric>(scene->pdef->getSolutionPath())->getStateCount());
        }
    }
    std::sort(times.begin(), times.end());
    std::sort(wall.begin(), wall.end());
    const auto n = static_cast<double>(times.size());
    Result r;
    r.medianUs = times[times.size() / 2];
    r.p90Us = times[std::min(times.size() - 1, static_cast<std::size_t>(0.9 * n))];
    r.wallMedianUs = wall[wall.size() / 2];
    r.success = ok / n;
    r.checks = checks / n;
    state.counters["cpu_median_us"] = r.medianUs;
    state.counters["cpu_p90_us"] = r.p90Us;
    state.counters["wall_median_us"] = r.wallMedianUs;
    state.counters["success"] = r.success;
    state.counters["checks"] = r.checks;
    state.counters["states"] = ok > 0 ? states / ok : 0.0;
    if (plannerName == "Bezier" && scene->controlPoints.empty())
    {
        state.counters["shape_us"] = 1e6 * shaping / n;
        state.counters["search_us"] = 1e6 * search / n;
        state.counters["shortcut_us"] = 1e6 * shortcut / n;
        state.counters["fit_us"] = 1e6 * fit / n;
        state.counters["single"] = single / n;
    }
    std::string key = plannerName;
    if (plannerName == "Bezier" && substeps != 10)
        key += "(substeps=" + std::to_string(substeps) + ")";
    if (lazy)
        key += "(lazy)";
    gResults[scene->name][key] = r;
}

}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    static std::vector<Scene> scenes;
    for (int c = 1; c <= 3; ++c)
        scenes.push_back(paperLayout(c));
    for (unsigned int s : {0u, 2u, 4u, 1u, 3u, 5u})
        scenes.push_back(clutter(s));
    for (unsigned int s : {0u, 1u, 2u, 3u})
        scenes.push_back(arm(s, 0.0));
    scenes.push_back(arm(0, 5.0));
    scenes.push_back(arm(1, 5.0));
    for (int c = 1; c <= 3; ++c)
        scenes.push_back(paperCurve(c));

    for (const Scene &scene : scenes)
    {
        const bool paper = !scene.controlPoints.empty();
        const bool slow = scene.name.find("_5us") != std::string::npos;
        const int iterations = slow ? 40 : 300;
        benchmark::RegisterBenchmark((scene.name + "/Bezier").c_str(), run, &scene, std::string("Bezier"), 10u, false)
            ->UseManualTime()
            ->Iterations(iterations)
            ->Unit(benchmark::kMicrosecond);
        if (paper)
            continue;
        benchmark::RegisterBenchmark((scene.name + "/Bezier_substeps1").c_str(), run, &scene, std::string("Bezier"), 1u,
                                     false)
            ->UseManualTime()
            ->Iterations(iterations)
            ->Unit(benchmark::kMicrosecond);
        benchmark::RegisterBenchmark((scene.name + "/Bezier_lazy").c_str(), run, &scene, std::string("Bezier"), 10u,
                                     true)
            ->UseManualTime()
            ->Iterations(iterations)
            ->Unit(benchmark::kMicrosecond);
        benchmark::RegisterBenchmark((scene.name + "/RRTConnect").c_str(), run, &scene, std::string("RRTConnect"), 0u,
                                     false)
            ->UseManualTime()
            ->Iterations(iterations)
            ->Unit(benchmark::kMicrosecond);
        benchmark::RegisterBenchmark((scene.name + "/RRTConnect_smooth").c_str(), run, &scene,
                                     std::string("RRTConnect+smooth"), 0u, false)
            ->UseManualTime()
            ->Iterations(iterations)
            ->Unit(benchmark::kMicrosecond);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();

    std::printf("\nMedian thread-CPU time per solve (us); wall-clock medians in brackets.\n");
    std::printf("%-14s %22s %22s %22s %22s %22s %8s %7s %7s\n", "problem", "Bezier", "Bezier substeps=1",
                "Bezier lazy_search", "RRTConnect", "RRTConnect+smooth", "Bez/RRTC", "Bez ok", "RRTC ok");
    for (const auto &[problem, planners] : gResults)
    {
        auto get = [&](const char *k)
        {
            const auto it = planners.find(k);
            return it == planners.end() ? Result{} : it->second;
        };
        const Result b = get("Bezier"), b1 = get("Bezier(substeps=1)"), bl = get("Bezier(lazy)"), r = get("RRTConnect"),
                     rs = get("RRTConnect+smooth");
        auto cell = [](const Result &x)
        {
            static char buffer[5][64];
            static int i = 0;
            i = (i + 1) % 5;
            std::snprintf(buffer[i], sizeof buffer[i], "%9.1f [%9.1f]", x.medianUs, x.wallMedianUs);
            return buffer[i];
        };
        std::printf("%-14s %22s %22s %22s %22s %22s %8.2f %7.2f %7.2f\n", problem.c_str(), cell(b), cell(b1), cell(bl),
                    cell(r), cell(rs), r.medianUs > 0 ? b.medianUs / r.medianUs : 0.0, b.success, r.success);
    }
    return 0;
}
