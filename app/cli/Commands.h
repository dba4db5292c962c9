#pragma once
// The CLI's commands: each reads its options, calls core, prints, and returns the exit code.
#include <optional>

namespace pathlab::core
{
class PlanningProblem;
struct PlanResult;
}  // namespace pathlab::core
#include <string>
#include <vector>

namespace pathlab::cli
{

struct CheckOptions
{
    std::string scene;
};

/// `pathlab import FILE.scene --robot URDF [--srdf F] [--group G] [--package DIR] [--start S --goal S] --out Y`.
struct ImportOptions
{
    std::string moveitScene;
    std::string robot;
    std::string srdf;
    std::string group;
    std::vector<std::string> packages;
    std::string start;  ///< SRDF group state; empty: no start written
    std::string goal;
    std::string toolLink;
    std::string out;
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
    std::string render;
    bool showGraph = false;
};

struct RenderOptions
{
    std::string scene;
    std::vector<std::string> results;
    std::string out;
    std::string size = "1280x720";
    std::string view;
    std::string geometry = "visual";  ///< the robot's "visual" or "collision" geometry
};

struct DemoOptions
{
    std::vector<std::string> scenes;
    std::string planner = "RRTConnect";
    double time = 1.0;
    unsigned int seed = 1;
};

struct CompareOptions
{
    std::vector<std::string> scenes;
    std::string config;
    std::string planners;
    std::optional<unsigned int> runs;
    std::optional<double> time;
    std::optional<unsigned int> seed;
    unsigned int jobs = 1;
    std::string shard;
    bool simplify = false;
    bool resume = false;
    bool pictures = true;
    std::vector<std::string> params;
    std::string out;
};

struct MergeOptions
{
    std::vector<std::string> inputs;
    std::string out;
    bool pictures = true;
};

int runCheck(const CheckOptions &options);
/// Imports a MoveIt `.scene` file with a robot into a scene file; prints what it wrote.
int runImport(const ImportOptions &options);
int runRender(const RenderOptions &options);
int runCompare(const CompareOptions &options);
int runMerge(const MergeOptions &options);
int runPlan(const PlanOptions &options);
int runDemo(const DemoOptions &options);
int runPlanners(bool namesOnly);
/// Renders a plan's result to a PNG (pathlab plan --render).
void renderPlan(const core::PlanningProblem &problem, const core::PlanResult &result, const std::string &file);

}  // namespace pathlab::cli
