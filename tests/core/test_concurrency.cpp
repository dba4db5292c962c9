// Issue 6, "Faults and load": eight threads planning on one scene at once give the same results as one at a
// time with the same seeds, and the collision checker answers the same from eight threads as from one.
// One PlanningProblem (one SpaceInformation, validity checker and CollisionChecker) is shared by all threads.
// These tests carry the CTest labels `core` and `concurrency`; the ThreadSanitizer build runs the latter.
#include <gtest/gtest.h>

#include <atomic>
#include <barrier>
#include <map>
#include <mutex>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <ompl/util/Console.h>

#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"

#include "../support/PaperScenes.h"

using namespace pathlab::core;
namespace fs = std::filesystem;

namespace
{

constexpr int kThreads = 8;

const PlanningProblem &problem(const std::string &name)
{
    static std::map<std::string, PlanningProblem> cache;
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(name);
    if (it == cache.end())
        it = cache.emplace(name, PlanningProblem::load(pathlab::test::paperScene(name))).first;
    return it->second;
}

/// What must not depend on which thread planned, or what the others did meanwhile.
struct Outcome
{
    std::string status;
    std::vector<std::vector<double>> path;
    bool recheckValid = false;
    bool operator==(const Outcome &o) const
    {
        return status == o.status && path == o.path && recheckValid == o.recheckValid;
    }
};

Outcome run(const PlanningProblem &p, const std::string &planner, unsigned int seed)
{
    PlanRequest request;
    request.planner = planner;
    request.seed = seed;
    // Every planner here finishes on a solution long before, so no timing is in the result. AStar's path
    // tightening stops at the deadline, though: with eight AStar threads on the arm, an ASan tree on a loaded
    // 2-core machine got near 30 s and returned less tightened paths, hence the sanitizer scale.
    request.timeLimit = 30.0 * PATHLAB_TEST_TIME_SCALE;
    PlanResult r = plan(p, request);
    return {r.status, r.jointPath, r.recheckValid};
}

struct Case
{
    std::string scene;
    std::string planner;
};

void PrintTo(const Case &c, std::ostream *os)
{
    *os << c.scene << "/" << c.planner;
}

class EightThreads : public ::testing::TestWithParam<Case>
{
protected:
    static void SetUpTestSuite()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    }
};

TEST_P(EightThreads, PlanningAtOnceGivesTheResultsOfOneAtATime)
{
    const PlanningProblem &p = problem(GetParam().scene);
    ASSERT_TRUE(p.usable());
    const std::string planner = GetParam().planner;

    std::vector<Outcome> sequential;
    for (int i = 0; i < kThreads; ++i)
        sequential.push_back(run(p, planner, 1000 + i));
    for (const Outcome &o : sequential)
        ASSERT_EQ(o.status, "Exact solution") << "pick planners that finish here, so time cannot change a result";
    // The seeds matter (otherwise equal results would prove nothing): sampling planners differ by seed.
    if (planner != "AStar" && planner != "WorkspaceAStar" && planner != "Bezier")
    {
        EXPECT_NE(sequential[0].path, sequential[1].path) << "seeds 1000 and 1001 gave the same path";
    }

    std::vector<Outcome> concurrent(kThreads);
    std::barrier start(kThreads);
    std::vector<std::thread> threads;
    for (int i = 0; i < kThreads; ++i)
        threads.emplace_back(
            [&, i]
            {
                start.arrive_and_wait();
                concurrent[i] = run(p, planner, 1000 + i);
            });
    for (auto &t : threads)
        t.join();
    for (int i = 0; i < kThreads; ++i)
    {
        EXPECT_TRUE(concurrent[i] == sequential[i])
            << planner << " seed " << 1000 + i << ": " << concurrent[i].status << " with " << concurrent[i].path.size()
            << " waypoints in a thread, " << sequential[i].status << " with " << sequential[i].path.size() << " alone";
        EXPECT_TRUE(concurrent[i].recheckValid);
    }
}

INSTANTIATE_TEST_SUITE_P(SharedProblem, EightThreads,
                         ::testing::Values(Case{"astar_case2", "RRTConnect"}, Case{"astar_case2", "RRT"},
                                           Case{"astar_case2", "KPIECE1"}, Case{"astar_case2", "WorkspaceAStar"},
                                           Case{"astar_case1_arm", "RRTConnect"}, Case{"astar_case1_arm", "BiEST"},
                                           Case{"bezier_case1", "Bezier"}, Case{"bezier_case1", "AStar"}),
                         [](const ::testing::TestParamInfo<Case> &info)
                         { return info.param.scene + "_" + info.param.planner; });

TEST(ConcurrentCollisionChecker, EightThreadsAnswerAsOneDoes)
{
    const PlanningProblem &p = problem("astar_case1_arm");
    const CollisionChecker &checker = p.collision();
    const auto &joints = p.robot().joints();
    std::mt19937 rng(7);
    std::vector<std::vector<double>> configurations(400, std::vector<double>(joints.size()));
    for (auto &q : configurations)
        for (std::size_t j = 0; j < joints.size(); ++j)
            q[j] = std::uniform_real_distribution<double>(joints[j].lower, joints[j].upper)(rng);

    struct Answer
    {
        bool collision = false;
        std::string what;
        double clearance = 0.0;
        bool operator==(const Answer &o) const
        {
            return collision == o.collision && what == o.what && clearance == o.clearance;
        }
    };
    auto answer = [&](const std::vector<double> &q)
    {
        CollisionReport report = checker.check(q.data());
        return Answer{report.collision, report.describe(), checker.clearance(q.data())};
    };
    std::vector<Answer> alone;
    int hits = 0;
    for (const auto &q : configurations)
    {
        alone.push_back(answer(q));
        hits += alone.back().collision;
    }
    ASSERT_GT(hits, 0);
    ASSERT_LT(hits, static_cast<int>(configurations.size()));

    // Each thread walks the list from its own offset, so different configurations are checked at once.
    std::vector<int> mismatches(kThreads, 0);
    std::barrier start(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back(
            [&, t]
            {
                start.arrive_and_wait();
                for (std::size_t k = 0; k < configurations.size(); ++k)
                {
                    const std::size_t i = (k + static_cast<std::size_t>(t) * 50) % configurations.size();
                    if (!(answer(configurations[i]) == alone[i]))
                        ++mismatches[t];
                }
            });
    for (auto &t : threads)
        t.join();
    for (int t = 0; t < kThreads; ++t)
        EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

}  // namespace
