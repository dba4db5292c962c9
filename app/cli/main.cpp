// `pathlab`: the headless command line. It wires CLI11 options to core and maps errors to exit codes:
//   0  success (check: scene usable; plan: exact solution)
//   1  the job ran but failed (scene not usable, no solution, path failed its re-check)
//   2  command-line usage error
//   3  bad input (file, scene, URDF, planner or parameter), with a one-line message on stderr
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "Commands.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Log.h"

int main(int argc, char **argv)
{
    using namespace pathlab;
    CLI::App app{"PathLab: collision-free path planning for the Lab-Volt 5250 with OMPL"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "pathlab 0.1.0");
    bool verbose = false;
    app.add_flag("-v,--verbose", verbose, "Print OMPL's informational messages");

    // CLI::PositiveNumber lets "nan" through and prints DBL_MAX as its upper bound.
    const CLI::Validator positiveSeconds(
        [](std::string &text) -> std::string
        {
            char *end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0.0)
                return "expected a positive number of seconds, got '" + text + "'";
            return {};
        },
        "SECONDS");

    cli::CheckOptions check;
    auto *checkCmd = app.add_subcommand("check", "Check a scene: robot, obstacles, start and goal validity");
    checkCmd->add_option("scene", check.scene, "Scene file (YAML)")->required();

    cli::ImportOptions importOpts;
    auto *importCmd = app.add_subcommand("import", "Import a MoveIt .scene file with a robot into a scene file");
    importCmd->add_option("moveit_scene", importOpts.moveitScene, "MoveIt planning scene (.scene text)")->required();
    importCmd->add_option("--robot", importOpts.robot, "Robot URDF")->required();
    importCmd->add_option("--srdf", importOpts.srdf, "Robot SRDF (planning groups, group states, disabled pairs)");
    importCmd->add_option("--group", importOpts.group, "SRDF planning group (default: the SRDF's first)");
    importCmd->add_option("--package", importOpts.packages, "Folder searched for package:// files (repeatable)");
    importCmd->add_option("--start", importOpts.start, "Start: an SRDF group state");
    importCmd->add_option("--goal", importOpts.goal, "Goal: an SRDF group state");
    importCmd->add_option("--tool-link", importOpts.toolLink, "Tool link (default: tcp, or the group's tip)");
    importCmd->add_option("--out", importOpts.out, "Scene file to write (YAML)")->required();

    cli::PlanOptions planOpts;
    auto *planCmd = app.add_subcommand("plan", "Plan one path in a scene");
    planCmd->add_option("scene", planOpts.scene, "Scene file (YAML)")->required();
    planCmd->add_option("--planner", planOpts.planner, "Planner name (see `pathlab planners`)")->capture_default_str();
    planCmd->add_option("--time", planOpts.time, "Time limit in seconds")
        ->capture_default_str()
        ->check(positiveSeconds);
    planCmd->add_option("--seed", planOpts.seed, "OMPL random seed");
    planCmd->add_flag("--simplify", planOpts.simplify, "Simplify the path with OMPL's PathSimplifier");
    planCmd->add_option("--param", planOpts.params, "Planner parameter NAME=VALUE (repeatable)");
    planCmd->add_option("--out", planOpts.out, "Write the result as JSON to this file");
    planCmd->add_option("--render", planOpts.render, "Render the scene and the path to this PNG");
    planCmd->add_flag("--show-graph", planOpts.showGraph,
                      "With --render: draw the planner's tree, roadmap or expanded nodes too");

    cli::RenderOptions renderOpts;
    auto *renderCmd = app.add_subcommand("render", "Render a scene (and plan results) to a PNG through OSMesa");
    renderCmd->add_option("scene", renderOpts.scene, "Scene file (YAML)")->required();
    renderCmd->add_option("--result", renderOpts.results, "A `pathlab plan --out` result to draw (repeatable)");
    renderCmd->add_option("--out", renderOpts.out, "PNG file to write")->required();
    renderCmd->add_option("--size", renderOpts.size, "Image size WIDTHxHEIGHT")->capture_default_str();
    renderCmd->add_option("--view", renderOpts.view, "Camera: iso, top, front or side (default iso; planar: top)");
    renderCmd->add_option("--geometry", renderOpts.geometry, "Robot geometry drawn: visual or collision")
        ->check(CLI::IsMember({"visual", "collision"}))
        ->capture_default_str();

    cli::DemoOptions demo;
    auto *demoCmd = app.add_subcommand("demo", "Check and plan every scene with RRTConnect; print a table");
    demoCmd->add_option("scenes", demo.scenes, "Scene files")->required();
    demoCmd->add_option("--planner", demo.planner, "Planner")->capture_default_str();
    demoCmd->add_option("--time", demo.time, "Time limit per scene in seconds")->capture_default_str();
    demoCmd->add_option("--seed", demo.seed, "OMPL random seed")->capture_default_str();

    cli::CompareOptions compare;
    auto *compareCmd = app.add_subcommand("compare", "Compare planners on scenes through OMPL's Benchmark");
    compareCmd->add_option("scenes", compare.scenes, "Scene files");
    compareCmd->add_option("--config", compare.config, "Comparison file (.cfg: [benchmark] and [planner] sections)");
    compareCmd->add_option("--planners", compare.planners,
                           "Comma-separated planners (LABEL=PLANNER allowed); default: PathLab's and a stock set");
    compareCmd->add_option("--runs", compare.runs, "Runs per planner and scene (default 20)");
    compareCmd->add_option("--time", compare.time, "Time limit per run in seconds (default 1)")->check(positiveSeconds);
    compareCmd->add_option("--seed", compare.seed, "Base seed (default 1)");
    compareCmd->add_option("--jobs", compare.jobs, "Worker processes")
        ->check(CLI::Range(1u, 256u))
        ->capture_default_str();
    compareCmd->add_option("--shard", compare.shard, "Run only part K of N of the run matrix (K/N)");
    compareCmd->add_flag("--simplify", compare.simplify, "Let OMPL's Benchmark simplify each solution");
    compareCmd->add_flag("--resume", compare.resume, "Continue the comparison in --out, skipping finished runs");
    compareCmd->add_flag("!--no-pictures", compare.pictures, "Do not render pictures of the best paths");
    compareCmd->add_option("--param", compare.params, "Planner parameter PLANNER.NAME=VALUE (repeatable)");
    compareCmd->add_option("--out", compare.out, "Output folder")->required();

    cli::MergeOptions merge;
    auto *mergeCmd = app.add_subcommand("merge", "Join the outputs of comparison shards into one report");
    mergeCmd->add_option("inputs", merge.inputs, "Shard output folders")->required();
    mergeCmd->add_option("--out", merge.out, "Output folder")->required();
    mergeCmd->add_flag("!--no-pictures", merge.pictures, "Do not render pictures of the best paths");

    auto *plannersCmd = app.add_subcommand("planners", "List every planner with its parameters");
    bool plannersNamesOnly = false;
    plannersCmd->add_flag("--names", plannersNamesOnly, "Names only, one per line");

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError &e)
    {
        int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }

    core::setLogLevel(verbose ? core::LogLevel::Info : core::LogLevel::Warning);
    core::installOmplForwarding();
    try
    {
        if (*checkCmd)
            return cli::runCheck(check);
        if (*importCmd)
            return cli::runImport(importOpts);
        if (*planCmd)
            return cli::runPlan(planOpts);
        if (*demoCmd)
            return cli::runDemo(demo);
        if (*renderCmd)
            return cli::runRender(renderOpts);
        if (*compareCmd)
            return cli::runCompare(compare);
        if (*mergeCmd)
            return cli::runMerge(merge);
        if (*plannersCmd)
            return cli::runPlanners(plannersNamesOnly);
    }
    catch (const core::Error &e)
    {
        std::cerr << "pathlab: error: " << e.what() << "\n";
        return 3;
    }
    catch (const std::exception &e)
    {
        std::cerr << "pathlab: internal error: " << e.what() << "\n";
        return 4;
    }
    return 2;
}
