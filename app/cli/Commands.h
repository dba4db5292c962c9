#pragma once
// The CLI's commands: each reads its options, calls core, prints, and returns the exit code.
#include <optional>
#include <string>
#include <vector>

namespace pathlab::cli {

struct CheckOptions
{
    std::string scene;
};

struct PlanOptions
{
    std::string scene;
    std::string planner = "RRTConnect";
    double time = 1.0;
    std::optional<unsigned int> seed;
    bool simplify = false;
    std::vector<std::string> params;
    std::string out;
};

struct DemoOptions
{
    std::vector<std::string> scenes;
    std::string planner = "RRTConnect";
    double time = 1.0;
    unsigned int seed = 1;
};

int runCheck(const CheckOptions &options);
int runPlan(const PlanOptions &options);
int runDemo(const DemoOptions &options);
int runPlanners(bool namesOnly);

}  // namespace pathlab::cli
