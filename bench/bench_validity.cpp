// Cost of one full state validity check of the 5250 (bounds, robot-obstacle broadphase + narrowphase,
// self-collision) in each paper scene, beside OMPL's own per-state costs on the same space; and along a
// Bezier path, where states pass close to obstacles, the check beside the certificate (the robot grown by
// motionBound() times half a motion step, FclStateValidityChecker::certify()).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "PaperProblems.h"
#include "pathlab/core/OmplGlue.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/SceneIO.h"

namespace
{

using pathlab::core::PlanningProblem;

// 1,024 uniformly sampled configurations, cycled through so caches see a realistic mix.
std::vector<ompl::base::State *> samples(const ompl::base::SpaceInformationPtr &si)
{
    // OMPL takes a seed only before its first random number (it logs an error after that).
    static const bool seeded = []
    {
        ompl::RNG::setSeed(42);
        return true;
    }();
    (void)seeded;
    auto sampler = si->allocStateSampler();
    std::vector<ompl::base::State *> states(1024);
    for (auto &s : states)
    {
        s = si->allocState();
        sampler->sampleUniform(s);
    }
    return states;
}

void BM_ValidityCheck(benchmark::State &state, const std::string &scene)
{
    const PlanningProblem &p = pathlab::bench::paperProblem(scene);
    const auto &si = p.spaceInformation();
    auto states = samples(si);
    std::size_t i = 0, valid = 0;
    for (auto _ : state)
    {
        valid += si->isValid(states[i]) ? 1 : 0;
        i = (i + 1) & 1023;
    }
    state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
    for (auto *s : states)
        si->freeState(s);
}

void BM_Clearance(benchmark::State &state, const std::string &scene)
{
    const PlanningProblem &p = pathlab::bench::paperProblem(scene);
    const auto &si = p.spaceInformation();
    auto states = samples(si);
    std::size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(p.validityChecker()->clearance(states[i]));
        i = (i + 1) & 1023;
    }
    for (auto *s : states)
        si->freeState(s);
}

/// The states of a Bezier path (seed 1) through @p scene, cycled through: isValid(), or certify().
void BM_CheckAlongBezierPath(benchmark::State &state, const std::string &scene, bool certify)
{
    const PlanningProblem &p = pathlab::bench::paperProblem(scene);
    const auto &si = p.spaceInformation();
    pathlab::core::PlanRequest request;
    request.planner = "Bezier";
    request.seed = 1;
    const pathlab::core::PlanResult result = pathlab::core::plan(p, request);
    std::vector<ompl::base::State *> states;
    for (const std::vector<double> &q : result.jointPath)
    {
        ompl::base::State *s = si->allocState();
        for (std::size_t j = 0; j < q.size(); ++j)
            s->as<ompl::base::RealVectorStateSpace::StateType>()->values[j] = q[j];
        states.push_back(s);
    }
    if (states.empty())
    {
        state.SkipWithError("no path");
        return;
    }
    std::size_t i = 0, yes = 0;
    for (auto _ : state)
    {
        yes += (certify ? p.validityChecker()->certify(states[i]) ==
                              pathlab::planners::ValidityCertifier::Certainty::Certified :
                          si->isValid(states[i])) ?
                   1 :
                   0;
        i = (i + 1) % states.size();
    }
    state.counters[certify ? "certified_fraction" : "valid_fraction"] =
        static_cast<double>(yes) / static_cast<double>(state.iterations());
    for (auto *s : states)
        si->freeState(s);
}

// OMPL's own per-state work on the same 5-D space, for scale.
void BM_OmplSampleUniform(benchmark::State &state)
{
    const auto &si = pathlab::bench::paperProblem("bezier_case1").spaceInformation();
    auto sampler = si->allocStateSampler();
    ompl::base::State *s = si->allocState();
    for (auto _ : state)
    {
        sampler->sampleUniform(s);
        benchmark::DoNotOptimize(s);
    }
    si->freeState(s);
}

void BM_OmplInterpolateAndDistance(benchmark::State &state)
{
    const auto &si = pathlab::bench::paperProblem("bezier_case1").spaceInformation();
    auto states = samples(si);
    ompl::base::State *out = si->allocState();
    std::size_t i = 0;
    for (auto _ : state)
    {
        si->getStateSpace()->interpolate(states[i], states[(i + 1) & 1023], 0.5, out);
        benchmark::DoNotOptimize(si->distance(states[i], out));
        i = (i + 1) & 1023;
    }
    si->freeState(out);
    for (auto *s : states)
        si->freeState(s);
}

// Building a problem from a parsed scene, as the desktop app does after every edit: the URDF, FK, FCL objects
// and the self-collision matrix, whose 10,000 samples are computed once per robot and process.
void BM_ProblemFromScene(benchmark::State &state)
{
    const pathlab::core::Scene scene =
        pathlab::core::loadScene(std::string(PATHLAB_SOURCE_DIR) + "/scenes/paper/bezier_case1.yaml");
    for (auto _ : state)
        benchmark::DoNotOptimize(PlanningProblem::fromScene(scene));
}

}  // namespace

BENCHMARK(BM_ProblemFromScene)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ValidityCheck, bezier_case1, std::string("bezier_case1"));
BENCHMARK_CAPTURE(BM_ValidityCheck, bezier_case2, std::string("bezier_case2"));
BENCHMARK_CAPTURE(BM_ValidityCheck, bezier_case3, std::string("bezier_case3"));
BENCHMARK_CAPTURE(BM_ValidityCheck, astar_case1_arm, std::string("astar_case1_arm"));
BENCHMARK_CAPTURE(BM_ValidityCheck, astar_case2_arm, std::string("astar_case2_arm"));
BENCHMARK_CAPTURE(BM_ValidityCheck, astar_case3_arm, std::string("astar_case3_arm"));
BENCHMARK_CAPTURE(BM_ValidityCheck, astar_case1_point, std::string("astar_case1"));
BENCHMARK_CAPTURE(BM_Clearance, bezier_case1, std::string("bezier_case1"));
BENCHMARK_CAPTURE(BM_CheckAlongBezierPath, bezier_case3_isValid, std::string("bezier_case3"), false);
BENCHMARK_CAPTURE(BM_CheckAlongBezierPath, bezier_case3_certify, std::string("bezier_case3"), true);
BENCHMARK_CAPTURE(BM_CheckAlongBezierPath, astar_case3_arm_isValid, std::string("astar_case3_arm"), false);
BENCHMARK_CAPTURE(BM_CheckAlongBezierPath, astar_case3_arm_certify, std::string("astar_case3_arm"), true);
BENCHMARK(BM_OmplSampleUniform);
BENCHMARK(BM_OmplInterpolateAndDistance);
BENCHMARK_MAIN();
