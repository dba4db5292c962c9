// Issue 15's speed targets on the Panda table-top scene (scenes/panda/table_reach.yaml), each beside a baseline
// from the same run:
//   - loading the Panda with its meshes (STL collision, DAE visual) and SRDF, the first time in the process and
//     again (every mesh file then comes from the cache), beside loading the 5250 paper scene;
//   - one state validity check with the collision meshes (FCL OBBRSS trees), beside the same robot with each
//     collision mesh replaced by its bounding box (primitives), on 1,024 uniform states;
//   - RRTConnect planning the table reach: the whole plan() (solve, re-check); counter solve_s is solve() alone.
// The box-Panda is written at start-up to a temporary folder: the URDF with every collision <mesh> replaced by
// a <box> of the mesh's bounds (centred by an <origin>), and the scene pointing at it.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Log.h"
#include "pathlab/core/Mesh.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"

namespace
{

namespace fs = std::filesystem;
using pathlab::core::PlanningProblem;

const fs::path kSource = PATHLAB_SOURCE_DIR;
const fs::path kPandaScene = kSource / "scenes/panda/table_reach.yaml";
const fs::path kPandaDescription = kSource / "scenes/robots/panda_description";

std::string readText(const fs::path &file)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

int boxPairsDisabled = 0;  ///< link pairs boxPandaScene() disabled beyond the SRDF's

/// The table scene with a Panda whose collision meshes are boxes (their bounds); written once per process.
fs::path boxPandaScene()
{
    static const fs::path scene = []
    {
        const fs::path dir = fs::temp_directory_path() / ("pathlab_bench_robot_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        std::string urdf = readText(kPandaDescription / "urdf/panda.urdf");
        const std::regex collisionMesh(
            "<collision>\\s*<geometry>\\s*<mesh filename=\"package://moveit_resources_panda_description/([^\"]+)\"\\s*/>"
            "\\s*</geometry>\\s*</collision>");
        std::string out;
        auto at = urdf.cbegin();
        for (std::sregex_iterator m(urdf.begin(), urdf.end(), collisionMesh), end; m != end; ++m)
        {
            const auto mesh =
                pathlab::core::loadMesh(kPandaDescription / (*m)[1].str(), Eigen::Vector3d::Ones(), "bench");
            const Eigen::Vector3d c = mesh->bounds.center(), s = mesh->bounds.sizes();
            std::ostringstream box;
            box << "<collision><origin xyz=\"" << c.x() << " " << c.y() << " " << c.z()
                << "\" rpy=\"0 0 0\"/><geometry><box size=\"" << s.x() << " " << s.y() << " " << s.z()
                << "\"/></geometry></collision>";
            out.append(at, (*m)[0].first);
            out += box.str();
            at = (*m)[0].second;
        }
        out.append(at, urdf.cend());
        std::ofstream(dir / "panda_boxes.urdf") << out;
        // Boxes overlap where meshes do not: pairs of links whose boxes touch at the start or goal are disabled in
        // a copy of the SRDF (the reason says so), found by loading until the scene is usable.
        std::string srdf = readText(kSource / "scenes/robots/panda_moveit_config/config/panda.srdf");
        const fs::path srdfCopy = dir / "panda_boxes.srdf";
        std::string yaml = readText(kPandaScene);
        yaml = std::regex_replace(yaml, std::regex("packages: \\[\\.\\./robots\\]"),
                                  "packages: [" + (kSource / "scenes/robots").string() + "]");
        yaml =
            std::regex_replace(yaml, std::regex("urdf: package://moveit_resources_panda_description/urdf/panda.urdf"),
                               "urdf: " + (dir / "panda_boxes.urdf").string());
        yaml = std::regex_replace(yaml,
                                  std::regex("srdf: package://moveit_resources_panda_moveit_config/config/panda.srdf"),
                                  "srdf: " + srdfCopy.string());
        std::ofstream(dir / "table_reach_boxes.yaml") << yaml;
        for (int attempt = 0; attempt < 20; ++attempt)
        {
            std::ofstream(srdfCopy) << srdf;
            const PlanningProblem p = PlanningProblem::load(dir / "table_reach_boxes.yaml");
            std::string extra;
            for (const auto *status : {&p.startStatus(), &p.goalStatus()})
                for (const auto &pair : status->collision.pairs)
                    if (pair.self && extra.empty())
                        extra = "<disable_collisions link1=\"" + pair.link + "\" link2=\"" + pair.other +
                                "\" reason=\"BoundingBoxes\"/>\n</robot>";
            if (extra.empty())
                break;
            srdf = std::regex_replace(srdf, std::regex("</robot>"), extra);
            ++boxPairsDisabled;
        }
        return dir / "table_reach_boxes.yaml";
    }();
    return scene;
}

const PlanningProblem &problem(const fs::path &scene)
{
    static std::map<fs::path, std::unique_ptr<PlanningProblem>> cache;
    auto &slot = cache[scene];
    if (!slot)
        slot = std::make_unique<PlanningProblem>(PlanningProblem::load(scene));
    return *slot;
}

void BM_Load(benchmark::State &state, const fs::path &scene)
{
    for (auto _ : state)
        benchmark::DoNotOptimize(PlanningProblem::load(scene));
}

void BM_Validity(benchmark::State &state, bool meshes)
{
    const PlanningProblem &p = problem(meshes ? kPandaScene : boxPandaScene());
    const auto &si = p.spaceInformation();
    // Loading the scene already drew OMPL random numbers, so OMPL's seed cannot be set here: the 1,024 states
    // differ between runs (the valid fraction shows how many are collision-free).
    auto sampler = si->allocStateSampler();
    std::vector<ompl::base::State *> states(1024);
    for (auto &s : states)
    {
        s = si->allocState();
        sampler->sampleUniform(s);
    }
    std::size_t i = 0, valid = 0;
    for (auto _ : state)
    {
        valid += si->isValid(states[i]) ? 1 : 0;
        i = (i + 1) & 1023;
    }
    state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
    if (!meshes)
        state.counters["extra_disabled_pairs"] = boxPairsDisabled;
    for (auto *s : states)
        si->freeState(s);
}

void BM_RRTConnect(benchmark::State &state, bool meshes)
{
    const PlanningProblem &p = problem(meshes ? kPandaScene : boxPandaScene());
    pathlab::core::PlanRequest request;
    request.planner = "RRTConnect";
    request.timeLimit = 5.0;
    std::size_t solved = 0;
    double planning = 0.0;
    for (auto _ : state)
    {
        const pathlab::core::PlanResult result = pathlab::core::plan(p, request);
        solved += result.solved ? 1 : 0;
        planning += result.planningTime;
    }
    state.counters["solved_fraction"] = static_cast<double>(solved) / static_cast<double>(state.iterations());
    state.counters["solve_s"] = planning / static_cast<double>(state.iterations());
}

const fs::path k5250Scene = kSource / "scenes/paper/astar_case1.yaml";

}  // namespace

// First: the process's first Panda load (no mesh read yet). One iteration, as only the first is cold.
BENCHMARK_CAPTURE(BM_Load, panda_first_load, kPandaScene)->Iterations(1)->Repetitions(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Load, panda_cached_meshes, kPandaScene)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Load, labvolt5250_paper_scene, k5250Scene)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Validity, panda_collision_meshes, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Validity, panda_bounding_boxes, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_RRTConnect, panda_collision_meshes, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RRTConnect, panda_bounding_boxes, false)->Unit(benchmark::kMillisecond);

int main(int argc, char **argv)
{
    pathlab::core::setLogLevel(pathlab::core::LogLevel::Warning);
    pathlab::core::installOmplForwarding();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
