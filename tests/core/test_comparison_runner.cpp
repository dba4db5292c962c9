// core's comparison runner, which `pathlab compare` and the desktop app share: the runnable cells, records on
// disk and through the callback, the same records whether run here or in worker processes, cancel between
// runs, and the two seeding modes behind it.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "pathlab/core/BenchmarkRun.h"
#include "pathlab/core/ComparisonRunner.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Seeding.h"

#include "../support/PaperScenes.h"
#include "../support/TempDir.h"

using namespace pathlab::core;
namespace fs = std::filesystem;

namespace
{

class ComparisonRunnerTest : public pathlab::test::TempDirTest
{
protected:
    ComparisonRunnerTest() : TempDirTest("runner") {}
    /// RRTConnect and AStar (both stop at their first path, so the records are deterministic) on a planar case
    /// with and one without Bezier control points, and the paper's own curve.
    static ComparisonSpec spec()
    {
        ComparisonSpec s;
        s.scenes = {pathlab::test::paperScene("astar_case2").string(),
                    pathlab::test::paperScene("bezier_case1").string()};
        s.planners = {{"RRTConnect", "RRTConnect", {}, std::nullopt},
                      {"AStar", "AStar", {}, std::nullopt},
                      {"BezierPaper", "BezierPaper", {}, std::nullopt}};
        s.runs = 2;
        s.timeLimit = 10.0;
        s.seed = 5;
        return s;
    }
};

/// What must not depend on where a run ran: its cell, seed, status, collision checks and path (exact doubles).
using Fingerprint = std::tuple<std::string, std::string, unsigned int, std::uint32_t, std::string, double,
                               std::vector<std::vector<double>>>;
std::map<std::size_t, Fingerprint> deterministic(const std::vector<RunRecord> &records)
{
    std::map<std::size_t, Fingerprint> out;
    for (const RunRecord &r : records)
        out[r.cell] = {r.scene,    r.label, r.run, r.seed, r.properties.at("status ENUM"), r.number("collision checks"),
                       r.jointPath};
    return out;
}

}  // namespace

TEST_F(ComparisonRunnerTest, ThePapersCurveHasNoCellsInScenesWithoutControlPoints)
{
    const LoadedComparison c = loadComparison(spec());
    ASSERT_EQ(c.sceneNames, (std::vector<std::string>{"astar_case2", "bezier_case1"}));
    EXPECT_EQ(runMatrix(c.spec, c.sceneNames).size(), 12u);
    ASSERT_EQ(c.cells.size(), 10u);  // BezierPaper runs only on bezier_case1
    for (const RunCell &cell : c.cells)
    {
        if (c.spec.planners[cell.planner].planner == "BezierPaper")
        {
            EXPECT_EQ(c.sceneNames[cell.scene], "bezier_case1");
        }
    }
    EXPECT_NO_THROW(checkPlannerConfigs(c));
    ComparisonSpec bad = spec();
    bad.planners[0].params = {{"range", "-1"}};
    EXPECT_THROW(checkPlannerConfigs(loadComparison(bad)), Error);
    ComparisonSpec twice = spec();
    twice.scenes.push_back(twice.scenes.front());
    EXPECT_THROW(loadComparison(twice), Error);
}

TEST_F(ComparisonRunnerTest, RunsHereWriteEachRecordAndHandItToTheCallback)
{
    const LoadedComparison c = loadComparison(spec());
    RunnerOptions options;
    options.recordsDir = dir_ / "runs";
    fs::create_directories(options.recordsDir);
    std::vector<RunRecord> seen;
    std::vector<std::string> lines;
    options.onFinished = [&](FinishedRun &run)
    {
        ASSERT_NE(run.record, nullptr);
        EXPECT_EQ(run.description, describeRun(*run.record));
        lines.push_back(run.description);
        seen.push_back(std::move(*run.record));
    };
    runComparison(c, c.cells, options);
    ASSERT_EQ(seen.size(), c.cells.size());
    EXPECT_TRUE(fs::exists(dir_ / "runs" / "part-0.jsonl"));
    EXPECT_EQ(deterministic(readRunRecords(dir_)), deterministic(seen));
    EXPECT_EQ(lines.front().rfind("astar_case2 RRTConnect #0: solved in ", 0), 0u) << lines.front();
    // The paper's case 1 curve collides (the scene's header says where): a deterministic failure.
    EXPECT_NE(lines.back().find("bezier_case1 BezierPaper #1: not solved"), std::string::npos) << lines.back();
}

TEST_F(ComparisonRunnerTest, WorkerProcessesRecordWhatOneThreadRecords)
{
    const LoadedComparison c = loadComparison(spec());
    RunnerOptions here;
    std::vector<RunRecord> alone;
    here.onFinished = [&](FinishedRun &run)
    {
        alone.push_back(*run.record);
    };
    runComparison(c, c.cells, here);

    RunnerOptions workers;
    workers.jobs = 3;
    workers.recordsDir = dir_ / "runs";
    workers.tag = "w";
    fs::create_directories(workers.recordsDir);
    std::size_t reported = 0;
    workers.onFinished = [&](FinishedRun &run)
    {
        EXPECT_EQ(run.record, nullptr);  // the record stays in the worker; its file has it
        EXPECT_NE(run.description.find(" #"), std::string::npos);
        ++reported;
    };
    runComparison(c, c.cells, workers);
    EXPECT_EQ(reported, c.cells.size());
    for (const char *file : {"w-0.jsonl", "w-1.jsonl", "w-2.jsonl"})
        EXPECT_TRUE(fs::exists(dir_ / "runs" / file)) << file;
    EXPECT_EQ(deterministic(readRunRecords(dir_)), deterministic(alone));
}

TEST_F(ComparisonRunnerTest, CancelStopsBetweenRuns)
{
    const LoadedComparison c = loadComparison(spec());
    std::atomic<bool> cancel{false};
    RunnerOptions options;
    options.cancel = &cancel;
    int runs = 0;
    options.onFinished = [&](FinishedRun &)
    {
        ++runs;
        cancel = true;
    };
    runComparison(c, c.cells, options);
    EXPECT_EQ(runs, 1);
}

TEST_F(ComparisonRunnerTest, AnInterruptedRecordIsCutOffWithANote)
{
    const LoadedComparison c = loadComparison(spec());
    fs::create_directories(dir_ / "runs");
    const RunRecord first = runCell(*c.problems[0], c.spec, c.cells[0]);
    {
        RunRecordFile file(dir_ / "runs" / "part-0.jsonl");
        file.append(first);
    }
    std::ofstream(dir_ / "runs" / "part-0.jsonl", std::ios::app) << "{\"cell\":1,\"scene\":\"astar_ca";
    RunnerOptions options;
    options.recordsDir = dir_ / "runs";
    std::vector<std::string> notes;
    options.onNotice = [&](const std::string &note)
    {
        notes.push_back(note);
    };
    runComparison(c, cellsWithoutRecords(c.cells, readRunRecords(dir_)), options);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("part-0.jsonl: dropping an incomplete last record (27 bytes)"), std::string::npos)
        << notes[0];
    const std::vector<RunRecord> all = readRunRecords(dir_);
    EXPECT_EQ(all.size(), c.cells.size());
    EXPECT_EQ(deterministic({all.front()}), deterministic({first}));
}

TEST(Seeding, ComparisonRunsDrawSamplerSeedsFromOmplsGeneratorPlansFromTheirOwnStream)
{
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(-1.0, 1.0);
    useSeededSamplers(*space);
    auto draw = [&](SamplerSeeding seeding)
    {
        SeedScope scope(42, seeding);
        scope.release();
        ompl::base::StateSamplerPtr sampler = space->allocStateSampler();
        ompl::base::State *state = space->allocState();
        sampler->sampleUniform(state);
        const double x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values[0];
        space->freeState(state);
        return x;
    };
    // Each mode reproduces itself.
    const double generator = draw(SamplerSeeding::ProcessGenerator);
    EXPECT_EQ(draw(SamplerSeeding::ProcessGenerator), generator);
    const double stream = draw(SamplerSeeding::ScopeStream);
    EXPECT_EQ(draw(SamplerSeeding::ScopeStream), stream);
    // And they are two different sources: the comparison mode is OMPL's reseeded generator, plain.
    EXPECT_NE(stream, generator);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // setSeed() complains once RNGs exist, and reseeds anyway
    ompl::RNG::setSeed(42);
    ompl::base::StateSamplerPtr plain = space->allocDefaultStateSampler();
    ompl::base::State *state = space->allocState();
    plain->sampleUniform(state);
    EXPECT_EQ(state->as<ompl::base::RealVectorStateSpace::StateType>()->values[0], generator);
    space->freeState(state);
    // A comparison-mode scope inside a plan's scope does not use the plan's stream.
    {
        SeedScope outer(42);
        outer.release();
        EXPECT_EQ(draw(SamplerSeeding::ProcessGenerator), generator);
    }
}

// Every comparison recorded so far (resumed and merged ones mix old and new records) has these numbers for the
// paper's Bezier case 1 with RRTConnect, base seed 1 (scripts/demo's configuration): a change of how runCell()
// seeds OMPL, or of what it measures, shows here.
TEST(RunCell, ReproducesTheRecordedRunsOfBezierCase1)
{
    ComparisonSpec spec;
    spec.scenes = {pathlab::test::paperScene("bezier_case1").string()};
    spec.planners = {{"RRTConnect", "RRTConnect", {}, 1.0}};
    spec.runs = 3;
    spec.timeLimit = 0.1;
    spec.seed = 1;
    const LoadedComparison c = loadComparison(spec);
    ASSERT_EQ(c.cells.size(), 3u);
    const struct
    {
        std::uint32_t seed;
        const char *length, *checks, *waypoints;
    } recorded[] = {{3534043299u, "4.125600791", "4962", "4"},
                    {3534087226u, "4.061987556", "4883", "3"},
                    {3533749109u, "3.107041383", "3737", "3"}};
    for (std::size_t i = 0; i < 3; ++i)
    {
        SCOPED_TRACE(i);
        const RunRecord r = runCell(*c.problems[0], c.spec, c.cells[i]);
        EXPECT_EQ(r.seed, recorded[i].seed);
        EXPECT_TRUE(r.solved());
        EXPECT_EQ(r.properties.at("joint path length REAL"), recorded[i].length);
        EXPECT_EQ(r.properties.at("collision checks INTEGER"), recorded[i].checks);
        EXPECT_EQ(r.properties.at("waypoints INTEGER"), recorded[i].waypoints);
    }
}
