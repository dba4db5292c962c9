// `pathlab`: the headless command line. It wires CLI11 options to core and maps errors to exit codes:
//   0  success (check: scene usable; plan: exact solution)
//   1  the job ran but failed (a start or goal in collision, no solution, path failed its re-check, the output
//      folder in use by another comparison, reports left incomplete)
//   2  command-line usage error
//   3  bad input (file, scene, URDF, planner or parameter), with a one-line message on stderr
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "Commands.h"
#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Log.h"
#include "pathlab/core/Names.h"

namespace
{

using namespace pathlab;

/// Validators more than one command uses.
struct Validators
{
    CLI::Validator positiveSeconds;
    CLI::Validator nonEmptyPath;
};

Validators makeValidators()
{
    // CLI::PositiveNumber lets "nan" through and prints DBL_MAX as its upper bound. The same limit for every
    // command: OMPL turns time limits into integer clock ticks, which 1e17 s overflows ("Timeout in 0 s").
    CLI::Validator positiveSeconds(
        [](std::string &text) -> std::string
        {
            char *end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0.0)
                return "expected a positive number of seconds, got '" + text + "'";
            if (v > core::kMaxComparisonTimeLimit)
                return "expected at most " + std::to_string(static_cast<long>(core::kMaxComparisonTimeLimit)) +
                       " seconds, got '" + text + "'";
            return {};
        },
        "SECONDS");
    // An empty --out would write into the current folder (compare) or nowhere (plan) without a word.
    CLI::Validator nonEmptyPath(
        [](std::string &text) -> std::string
        { return text.empty() ? std::string("expected a file or folder name, got an empty one") : std::string(); },
        "PATH");
    return {positiveSeconds, nonEmptyPath};
}

/// Every command's options, filled by CLI11, and which command was chosen.
struct CommandLine
{
    cli::CheckOptions check;
    cli::ImportOptions importing;
    cli::PlanOptions plan;
    cli::RenderOptions render;
    cli::DemoOptions demo;
    cli::CompareOptions compare;
    cli::MergeOptions merge;
    bool plannerNamesOnly = false;
    bool verbose = false;
    /// (subcommand, what running it does), in the order they are offered.
    std::vector<std::pair<CLI::App *, std::function<int()>>> commands;
};

void addCheckPlanRender(CLI::App &app, CommandLine &c, const Validators &v)
{
    auto *check = app.add_subcommand("check", "Check a scene: robot, obstacles, start and goal validity");
    check->add_option("scene", c.check.scene, "Scene file (YAML)")->required();
    c.commands.emplace_back(check, [&c] { return cli::runCheck(c.check); });

    auto *importCmd = app.add_subcommand("import", "Import a MoveIt .scene file with a robot into a scene file");
    importCmd->add_option("moveit_scene", c.importing.moveitScene, "MoveIt planning scene (.scene text)")->required();
    importCmd->add_option("--robot", c.importing.robot, "Robot URDF")->required();
    importCmd->add_option("--srdf", c.importing.srdf, "Robot SRDF (planning groups, group states, disabled pairs)");
    importCmd->add_option("--group", c.importing.group, "SRDF planning group (default: the SRDF's first)");
    importCmd->add_option("--package", c.importing.packages, "Folder searched for package:// files (repeatable)");
    importCmd->add_option("--start", c.importing.start, "Start: an SRDF group state");
    importCmd->add_option("--goal", c.importing.goal, "Goal: an SRDF group state");
    importCmd->add_option("--tool-link", c.importing.toolLink, "Tool link (default: tcp, or the group's tip)");
    importCmd->add_option("--out", c.importing.out, "Scene file to write (YAML)")->required()->check(v.nonEmptyPath);
    c.commands.emplace_back(importCmd, [&c] { return cli::runImport(c.importing); });

    auto *plan = app.add_subcommand("plan", "Plan one path in a scene");
    plan->add_option("scene", c.plan.scene, "Scene file (YAML)")->required();
    plan->add_option("--planner", c.plan.planner, "Planner name (see `pathlab planners`)")->capture_default_str();
    plan->add_option("--time", c.plan.time, "Time limit in seconds")->capture_default_str()->check(v.positiveSeconds);
    plan->add_option("--seed", c.plan.seed, "OMPL random seed");
    plan->add_flag("--simplify", c.plan.simplify, "Simplify the path with OMPL's PathSimplifier");
    plan->add_option("--param", c.plan.params, "Planner parameter NAME=VALUE (repeatable)");
    plan->add_option("--out", c.plan.out, "Write the result as JSON to this file")->check(v.nonEmptyPath);
    plan->add_option("--render", c.plan.render, "Render the scene and the path to this PNG")->check(v.nonEmptyPath);
    plan->add_flag("--show-graph", c.plan.showGraph,
                   "With --render: draw the planner's tree, roadmap or expanded nodes too");
    c.commands.emplace_back(plan, [&c] { return cli::runPlan(c.plan); });

    auto *render = app.add_subcommand("render", "Render a scene (and plan results) to a PNG through OSMesa");
    render->add_option("scene", c.render.scene, "Scene file (YAML)")->required();
    render->add_option("--result", c.render.results, "A `pathlab plan --out` result to draw (repeatable)");
    render->add_option("--out", c.render.out, "PNG file to write")->required()->check(v.nonEmptyPath);
    render->add_option("--size", c.render.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    render->add_option("--view", c.render.view, "Camera: iso, top, front or side (default iso; planar: top)");
    render->add_option("--geometry", c.render.geometry, "Robot geometry drawn: visual or collision")
        ->check(CLI::IsMember({"visual", "collision"}))
        ->capture_default_str();
    c.commands.emplace_back(render, [&c] { return cli::runRender(c.render); });

    auto *demo = app.add_subcommand("demo", "Check and plan every scene with RRTConnect; print a table");
    demo->add_option("scenes", c.demo.scenes, "Scene files")->required();
    demo->add_option("--planner", c.demo.planner, "Planner")->capture_default_str();
    demo->add_option("--time", c.demo.time, "Time limit per scene in seconds")
        ->capture_default_str()
        ->check(v.positiveSeconds);
    demo->add_option("--seed", c.demo.seed, "OMPL random seed")->capture_default_str();
    c.commands.emplace_back(demo, [&c] { return cli::runDemo(c.demo); });
}

void addCompareMergePlanners(CLI::App &app, CommandLine &c, const Validators &v)
{
    auto *compare = app.add_subcommand("compare", "Compare planners on scenes through OMPL's Benchmark");
    compare->add_option("scenes", c.compare.scenes, "Scene files");
    compare->add_option("--config", c.compare.config, "Comparison file (.cfg: [benchmark] and [planner] sections)");
    compare->add_option("--planners", c.compare.planners,
                        "Comma-separated planners (LABEL=PLANNER allowed); default: PathLab's and a stock set");
    compare->add_option("--runs", c.compare.runs, "Runs per planner and scene (default 20)");
    compare->add_option("--time", c.compare.time, "Time limit per run in seconds (default 1)")
        ->check(v.positiveSeconds);
    compare->add_option("--seed", c.compare.seed, "Base seed (default 1)");
    compare->add_option("--jobs", c.compare.jobs, "Worker processes")
        ->check(CLI::Range(1u, 256u))
        ->capture_default_str();
    compare->add_option("--shard", c.compare.shard, "Run only part K of N of the run matrix (K/N)");
    compare->add_flag("--simplify", c.compare.simplify, "Let OMPL's Benchmark simplify each solution");
    compare->add_flag("--resume", c.compare.resume, "Continue the comparison in --out, skipping finished runs");
    compare->add_flag("!--no-pictures", c.compare.pictures, "Do not render pictures of the best paths");
    compare->add_option("--param", c.compare.params, "Planner parameter PLANNER.NAME=VALUE (repeatable)");
    compare->add_option("--out", c.compare.out, "Output folder")->required()->check(v.nonEmptyPath);
    c.commands.emplace_back(compare, [&c] { return cli::runCompare(c.compare); });

    auto *merge = app.add_subcommand("merge", "Join the outputs of comparison shards into one report");
    merge->add_option("inputs", c.merge.inputs, "Shard output folders")->required();
    merge->add_option("--out", c.merge.out, "Output folder")->required()->check(v.nonEmptyPath);
    merge->add_flag("!--no-pictures", c.merge.pictures, "Do not render pictures of the best paths");
    c.commands.emplace_back(merge, [&c] { return cli::runMerge(c.merge); });

    auto *planners = app.add_subcommand("planners", "List every planner with its parameters");
    planners->add_flag("--names", c.plannerNamesOnly, "Names only, one per line");
    c.commands.emplace_back(planners, [&c] { return cli::runPlanners(c.plannerNamesOnly); });
}

/// Runs the chosen command and maps what it throws to an exit code (the table at the top of this file).
int runChosen(const CommandLine &c)
{
    try
    {
        for (const auto &[command, run] : c.commands)
            if (*command)
                return run();
    }
    // Messages quote what files hold (names, paths, plugin strings): printed through terminalSafe(), so no
    // escape sequence in them reaches the terminal.
    catch (const core::JobFailed &e)
    {
        std::cerr << "pathlab: " << core::terminalSafe(e.what(), true) << "\n";
        return 1;
    }
    catch (const core::Error &e)
    {
        std::cerr << "pathlab: error: " << core::terminalSafe(e.what(), true) << "\n";
        return 3;
    }
    catch (const std::exception &e)
    {
        std::cerr << "pathlab: internal error: " << core::terminalSafe(e.what(), true) << "\n";
        return 4;
    }
    return 2;
}

}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"PathLab: collision-free path planning for the Lab-Volt 5250 with OMPL"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "pathlab 0.1.0");
    CommandLine commandLine;
    app.add_flag("-v,--verbose", commandLine.verbose, "Print OMPL's informational messages");
    const Validators validators = makeValidators();
    addCheckPlanRender(app, commandLine, validators);
    addCompareMergePlanners(app, commandLine, validators);
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError &e)
    {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    core::setLogLevel(commandLine.verbose ? core::LogLevel::Info : core::LogLevel::Warning);
    core::installOmplForwarding();
    return runChosen(commandLine);
}
