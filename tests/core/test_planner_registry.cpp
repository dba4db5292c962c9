// PlannerRegistry (issue 3, run-time loading): OMPL's planners under their OMPL names, PathLab's own
// through the library's entry point, third-party plugins loaded from a file or discovered through
// PATHLAB_PLUGIN_PATH, broken plugins reported with the loader's message and skipped, and no plugin ever
// taken from the current directory.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/PlannerRegistry.h"
#include <fstream>
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/Problem.h"
#include "pathlab/planners/Plugin.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;
using pathlab::core::PlannerOrigin;
using pathlab::core::PlannerRegistry;
using pathlab::core::PluginLoadError;

const fs::path kThirdParty = PATHLAB_TEST_THIRDPARTY_PLUGIN;
const fs::path kThirdPartyDir = PATHLAB_TEST_THIRDPARTY_PLUGIN_DIR;
const fs::path kNotAPlugin = PATHLAB_TEST_NOT_A_PLUGIN;
const fs::path kNotAPluginDir = PATHLAB_TEST_NOT_A_PLUGIN_DIR;
const fs::path kWrongAbi = PATHLAB_TEST_WRONG_ABI_PLUGIN;
const fs::path kWrongAbiDir = PATHLAB_TEST_WRONG_ABI_PLUGIN_DIR;
const fs::path kWrongOmpl = PATHLAB_TEST_WRONG_OMPL_PLUGIN;

ob::SpaceInformationPtr unitSquare()
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    return si;
}

/// Errors recorded for @p library (same file, however the path was spelt).
std::vector<PluginLoadError> errorsFor(const PlannerRegistry &registry, const fs::path &library)
{
    std::vector<PluginLoadError> out;
    for (const auto &e : registry.loadErrors())
    {
        std::error_code ec;
        if (e.library == library || fs::equivalent(e.library, library, ec))
            out.push_back(e);
    }
    return out;
}

std::string describeErrors(const PlannerRegistry &registry)
{
    std::string out;
    for (const auto &e : registry.loadErrors())
        out += "  " + e.library.string() + ": " + e.message + "\n";
    return out.empty() ? "  (none)\n" : out;
}

/// Restores PATHLAB_PLUGIN_PATH and the working directory after each test, so tests that change them stay
/// independent when the whole program runs in one process.
class PlannerRegistryTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        if (const char *env = std::getenv("PATHLAB_PLUGIN_PATH"))
            savedPath_ = env;
        savedCwd_ = fs::current_path();
        unsetenv("PATHLAB_PLUGIN_PATH");
    }
    void TearDown() override
    {
        fs::current_path(savedCwd_);
        if (savedPath_)
            setenv("PATHLAB_PLUGIN_PATH", savedPath_->c_str(), 1);
        else
            unsetenv("PATHLAB_PLUGIN_PATH");
        std::error_code ec;
        if (!tempDir_.empty())
            fs::remove_all(tempDir_, ec);
    }
    /// A fresh empty folder, removed after the test.
    fs::path makeTempDir()
    {
        std::string pattern = (fs::temp_directory_path() / "pathlab-registry-XXXXXX").string();
        EXPECT_NE(mkdtemp(pattern.data()), nullptr);
        tempDir_ = pattern;
        return tempDir_;
    }

private:
    std::optional<std::string> savedPath_;
    fs::path savedCwd_;
    fs::path tempDir_;
};

TEST_F(PlannerRegistryTest, OmplGeometricPlannersUnderTheirOmplNames)
{
    PlannerRegistry registry;
    ob::SpaceInformationPtr si = unitSquare();
    for (const char *name :
         {"RRT",         "RRTConnect", "RRTstar",  "InformedRRTstar", "PRM",      "PRMstar", "LazyPRM",
          "LazyPRMstar", "KPIECE1",    "BKPIECE1", "LBKPIECE1",       "EST",      "BiEST",   "SBL",
          "STRIDE",      "FMT",        "BFMT",     "BITstar",         "ABITstar", "AITstar", "TRRT",
          "LBTRRT",      "SPARS",      "SPARStwo"})
    {
        SCOPED_TRACE(name);
        const auto *factory = registry.find(name);
        ASSERT_NE(factory, nullptr);
        EXPECT_EQ(factory->origin, PlannerOrigin::Ompl);
        EXPECT_FALSE(factory->description.empty());
        ob::PlannerPtr planner = registry.allocate(name, si);
        ASSERT_NE(planner, nullptr);
        // The registry name is the planner's own name, so results and logs agree with OMPL's tools; BIT* and
        // ABIT* default to their k-nearest variants, which OMPL itself names (and in setup() renames) "k" + name.
        const bool kNearest = std::string(name) == "BITstar" || std::string(name) == "ABITstar";
        EXPECT_EQ(planner->getName(), kNearest ? "k" + std::string(name) : std::string(name));
    }
}

TEST_F(PlannerRegistryTest, PathLabPlannersComeFromTheLibraryEntryPoint)
{
    const PathlabPlannerPlugin *own = pathlab_planner_plugin();
    ASSERT_NE(own, nullptr);
    EXPECT_EQ(own->abiVersion, PATHLAB_PLUGIN_ABI_VERSION);
    ASSERT_EQ(own->plannerCount, 4);
    std::vector<std::string> table;
    for (int i = 0; i < own->plannerCount; ++i)
    {
        ASSERT_NE(own->planners[i].name, nullptr);
        ASSERT_NE(own->planners[i].description, nullptr);
        EXPECT_GT(std::string(own->planners[i].description).size(), 10u);
        table.emplace_back(own->planners[i].name);
    }
    EXPECT_EQ(table, (std::vector<std::string>{"AStar", "WorkspaceAStar", "Bezier", "BezierPaper"}));

    PlannerRegistry registry;
    ob::SpaceInformationPtr si = unitSquare();
    for (const std::string &name : table)
    {
        SCOPED_TRACE(name);
        const auto *factory = registry.find(name);
        ASSERT_NE(factory, nullptr);
        EXPECT_EQ(factory->origin, PlannerOrigin::PathLab);
        EXPECT_NE(factory->library.find("libpathlab_planners.so"), std::string::npos) << factory->library;
        ob::PlannerPtr planner = registry.allocate(name, si);
        ASSERT_NE(planner, nullptr);
        EXPECT_EQ(planner->getName(), name);
    }
    EXPECT_TRUE(registry.loadErrors().empty()) << describeErrors(registry);
}

TEST_F(PlannerRegistryTest, AllocatorsReturnNullInsteadOfThrowing)
{
    // A null SpaceInformation makes OMPL's Planner constructor throw; the C boundary must not see that.
    const PathlabPlannerPlugin *own = pathlab_planner_plugin();
    for (int i = 0; i < own->plannerCount; ++i)
    {
        SCOPED_TRACE(own->planners[i].name);
        ob::PlannerPtr planner;
        EXPECT_NO_THROW(planner = own->planners[i].allocate(nullptr));
        EXPECT_EQ(planner, nullptr);
    }
    // The registry turns that nullptr into its one error type, naming the planner.
    PlannerRegistry registry;
    try
    {
        registry.allocate("AStar", nullptr);
        ADD_FAILURE() << "allocating with a null SpaceInformation should fail";
    }
    catch (const pathlab::core::Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("'AStar'"), std::string::npos) << e.what();
    }
}

TEST_F(PlannerRegistryTest, UnknownPlannerNamesTheKnownOnes)
{
    PlannerRegistry registry;
    try
    {
        registry.allocate("NoSuchPlanner", unitSquare());
        ADD_FAILURE() << "expected an error";
    }
    catch (const pathlab::core::Error &e)
    {
        std::string message = e.what();
        EXPECT_NE(message.find("unknown planner 'NoSuchPlanner'"), std::string::npos) << message;
        EXPECT_NE(message.find("AStar"), std::string::npos) << message;
        EXPECT_NE(message.find("RRTConnect"), std::string::npos) << message;
    }
}

TEST_F(PlannerRegistryTest, LoadedThirdPartyPluginAddsItsPlannerAndSolves)
{
    PlannerRegistry registry;
    ASSERT_EQ(registry.find("StraightLine"), nullptr) << "the fixture must not be found without being asked for";
    ASSERT_TRUE(registry.loadPlugin(kThirdParty)) << describeErrors(registry);
    EXPECT_TRUE(registry.loadErrors().empty()) << describeErrors(registry);
    const auto *factory = registry.find("StraightLine");
    ASSERT_NE(factory, nullptr);
    EXPECT_EQ(factory->origin, PlannerOrigin::Plugin);
    EXPECT_EQ(factory->library, kThirdParty.string());
    EXPECT_FALSE(factory->description.empty());

    // Loading it again is a no-op, not a second copy of every planner.
    std::size_t count = registry.planners().size();
    EXPECT_TRUE(registry.loadPlugin(kThirdParty));
    EXPECT_EQ(registry.planners().size(), count);
    EXPECT_TRUE(registry.loadErrors().empty()) << describeErrors(registry);

    og::SimpleSetup ss(unitSquare());
    ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
    start[0] = 0.1;
    start[1] = 0.2;
    goal[0] = 0.8;
    goal[1] = 0.9;
    ss.setStartAndGoalStates(start, goal);
    ob::PlannerPtr planner = registry.allocate("StraightLine", ss.getSpaceInformation());
    EXPECT_EQ(planner->getName(), "StraightLine");
    ss.setPlanner(planner);
    ASSERT_EQ(ss.solve(ob::timedPlannerTerminationCondition(1.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &path = ss.getSolutionPath();
    ASSERT_EQ(path.getStateCount(), 2u);
    EXPECT_NEAR(path.length(), std::hypot(0.7, 0.7), 1e-12);
    EXPECT_TRUE(path.check());
}

TEST_F(PlannerRegistryTest, LibraryWithoutEntryPointIsReportedAndSkipped)
{
    PlannerRegistry registry;
    std::size_t count = registry.planners().size();
    EXPECT_FALSE(registry.loadPlugin(kNotAPlugin));
    auto errors = errorsFor(registry, kNotAPlugin);
    ASSERT_EQ(errors.size(), 1u) << describeErrors(registry);
    EXPECT_NE(errors[0].message.find("no pathlab_planner_plugin entry point"), std::string::npos) << errors[0].message;
    // The fixture links pathlab_planners: its entry point, reachable through the fixture's dependencies,
    // must not be mistaken for the fixture's own (that would re-add AStar & co. as "duplicates").
    EXPECT_EQ(registry.loadErrors().size(), 1u) << describeErrors(registry);
    EXPECT_EQ(registry.planners().size(), count);
}

TEST_F(PlannerRegistryTest, WrongAbiVersionIsReportedAndSkipped)
{
    PlannerRegistry registry;
    std::size_t count = registry.planners().size();
    EXPECT_FALSE(registry.loadPlugin(kWrongAbi));
    auto errors = errorsFor(registry, kWrongAbi);
    ASSERT_EQ(errors.size(), 1u) << describeErrors(registry);
    EXPECT_NE(errors[0].message.find("ABI version"), std::string::npos) << errors[0].message;
    EXPECT_NE(errors[0].message.find(std::to_string(PATHLAB_PLUGIN_ABI_VERSION + 1)), std::string::npos)
        << errors[0].message;
    EXPECT_EQ(registry.find("WrongAbiPlanner"), nullptr);
    EXPECT_EQ(registry.planners().size(), count);
}

TEST_F(PlannerRegistryTest, PluginBuiltAgainstAnotherOmplIsRefusedNamingBothVersions)
{
    // Plugin.h: the ABI is C++ (shared_ptr, OMPL's classes), so a plugin built against another OMPL cannot work.
    PlannerRegistry registry;
    std::size_t count = registry.planners().size();
    EXPECT_FALSE(registry.loadPlugin(kWrongOmpl));
    auto errors = errorsFor(registry, kWrongOmpl);
    ASSERT_EQ(errors.size(), 1u) << describeErrors(registry);
    EXPECT_EQ(errors[0].message,
              "plugin built against OMPL 1.6.2, this PathLab uses OMPL 1.5.2: rebuild the plugin "
              "against OMPL 1.5.2");
    EXPECT_EQ(registry.find("WrongOmplPlanner"), nullptr);
    EXPECT_EQ(registry.planners().size(), count);
    EXPECT_EQ(pathlab_planner_plugin()->omplVersion, PATHLAB_PLUGIN_OMPL_VERSION);
}

TEST_F(PlannerRegistryTest, MissingFileReportsTheLoadersMessage)
{
    PlannerRegistry registry;
    fs::path missing = kThirdPartyDir / "libdoes_not_exist.so";
    EXPECT_FALSE(registry.loadPlugin(missing));
    ASSERT_EQ(registry.loadErrors().size(), 1u) << describeErrors(registry);
    const std::string &message = registry.loadErrors()[0].message;
    // dlerror()'s own words, naming the file: what a user needs to fix a typo in a path.
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
    EXPECT_NE(message.find("libdoes_not_exist.so"), std::string::npos) << message;
}

TEST_F(PlannerRegistryTest, ExplicitRelativePathIsAFileNotALibrarySearch)
{
    // loadPlugin("libthirdparty_planner.so") names a file relative to the working directory. dlopen()
    // would search LD_LIBRARY_PATH and the system folders for a name without a slash instead.
    fs::path dir = makeTempDir();
    fs::copy_file(kThirdParty, dir / "libthirdparty_copy.so");
    fs::current_path(dir);
    PlannerRegistry registry;
    EXPECT_TRUE(registry.loadPlugin("libthirdparty_copy.so")) << describeErrors(registry);
    EXPECT_NE(registry.find("StraightLine"), nullptr);
}

TEST_F(PlannerRegistryTest, DiscoveryFollowsPathlabPluginPath)
{
    setenv("PATHLAB_PLUGIN_PATH",
           (kNotAPluginDir.string() + ":" + kThirdPartyDir.string() + ":" + kWrongAbiDir.string() +
            ":/nonexistent/pathlab-plugins")
               .c_str(),
           1);
    auto searched = PlannerRegistry::pluginSearchPath();
    ASSERT_EQ(searched.size(), 5u);  // own folder first, then the four entries in order
    EXPECT_EQ(searched[2], kThirdPartyDir);

    PlannerRegistry registry;
    registry.discoverPlugins();
    const auto *factory = registry.find("StraightLine");
    ASSERT_NE(factory, nullptr) << describeErrors(registry);
    EXPECT_EQ(factory->origin, PlannerOrigin::Plugin);
    EXPECT_TRUE(fs::equivalent(factory->library, kThirdParty));

    // The broken ones are reported with the loader's reason and skipped; the rest still loads.
    auto notPlugin = errorsFor(registry, kNotAPlugin);
    ASSERT_EQ(notPlugin.size(), 1u) << describeErrors(registry);
    EXPECT_NE(notPlugin[0].message.find("no pathlab_planner_plugin entry point"), std::string::npos);
    auto wrongAbi = errorsFor(registry, kWrongAbi);
    ASSERT_EQ(wrongAbi.size(), 1u) << describeErrors(registry);
    EXPECT_NE(wrongAbi[0].message.find("ABI version"), std::string::npos);
    auto missing = errorsFor(registry, "/nonexistent/pathlab-plugins");
    EXPECT_EQ(missing.size(), 1u) << describeErrors(registry);
    EXPECT_EQ(registry.loadErrors().size(), 3u) << describeErrors(registry);
    EXPECT_EQ(registry.find("WrongAbiPlanner"), nullptr);
}

TEST_F(PlannerRegistryTest, OwnLibraryFolderIsSearchedFirstAndOnlyForPathLabLibraries)
{
    auto searched = PlannerRegistry::pluginSearchPath();
    ASSERT_EQ(searched.size(), 1u);
    PlannerRegistry registry;
    const auto *astar = registry.find("AStar");
    ASSERT_NE(astar, nullptr);
    EXPECT_TRUE(fs::equivalent(searched[0], fs::path(astar->library).parent_path()))
        << searched[0] << " vs " << astar->library;

    // Discovering there finds libpathlab_planners.so itself, which is already registered: no duplicates.
    std::size_t count = registry.planners().size();
    registry.discoverPlugins();
    EXPECT_EQ(registry.planners().size(), count);
    EXPECT_TRUE(registry.loadErrors().empty()) << describeErrors(registry);
}

TEST_F(PlannerRegistryTest, PluginInTheWorkingDirectoryIsNotLoaded)
{
    fs::path dir = makeTempDir();
    // Named as PathLab's own libraries are, so only the folder decides.
    fs::copy_file(kThirdParty, dir / "libpathlab_planted.so");
    fs::copy_file(kThirdParty, dir / "libthirdparty_planner.so");
    fs::current_path(dir);

    PlannerRegistry registry;
    registry.discoverPlugins();
    EXPECT_EQ(registry.find("StraightLine"), nullptr) << "a plugin was loaded from the working directory";
    for (const fs::path &folder : PlannerRegistry::pluginSearchPath())
    {
        std::error_code ec;
        EXPECT_FALSE(fs::equivalent(folder, dir, ec)) << folder;
    }
}

TEST_F(PlannerRegistryTest, EmptyPluginPathEntryIsNotTheWorkingDirectory)
{
    fs::path dir = makeTempDir();
    fs::copy_file(kThirdParty, dir / "libthirdparty_planner.so");
    fs::current_path(dir);
    // In PATH-like variables an empty entry traditionally means "."; here it must mean nothing.
    const std::vector<std::string> values = {":", "", "::", ":" + kNotAPluginDir.string() + ":"};
    for (const std::string &value : values)
    {
        SCOPED_TRACE("PATHLAB_PLUGIN_PATH='" + value + "'");
        setenv("PATHLAB_PLUGIN_PATH", value.c_str(), 1);
        PlannerRegistry registry;
        registry.discoverPlugins();
        EXPECT_EQ(registry.find("StraightLine"), nullptr) << "an empty entry loaded the working directory";
        for (const auto &e : registry.loadErrors())
            EXPECT_TRUE(fs::equivalent(e.library, kNotAPlugin)) << e.library << ": " << e.message;
    }
}

TEST_F(PlannerRegistryTest, RelativePluginPathEntryIsReportedNotSearched)
{
    // Decision (docs/robustness.md): a relative entry would make what loads depend on the working directory,
    // so it is not searched, and the user is told why.
    fs::path dir = makeTempDir();
    fs::create_directories(dir / "plugins");
    fs::copy_file(kThirdParty, dir / "plugins" / "libthirdparty_planner.so");
    fs::current_path(dir);
    setenv("PATHLAB_PLUGIN_PATH", ("plugins:./plugins:" + kWrongAbiDir.string()).c_str(), 1);
    const auto searched = PlannerRegistry::pluginSearchPath();
    ASSERT_EQ(searched.size(), 2u);  // own folder and the absolute entry
    EXPECT_EQ(searched[1], kWrongAbiDir);
    PlannerRegistry registry;
    registry.discoverPlugins();
    EXPECT_EQ(registry.find("StraightLine"), nullptr) << "a relative PATHLAB_PLUGIN_PATH entry was searched";
    int relative = 0;
    for (const auto &e : registry.loadErrors())
        if (e.message.find("relative") != std::string::npos)
        {
            ++relative;
            EXPECT_TRUE(e.library == "plugins" || e.library == "./plugins") << e.library;
        }
    EXPECT_EQ(relative, 2) << describeErrors(registry);
}

TEST_F(PlannerRegistryTest, SceneFileCannotNameAPlugin)
{
    // A scene has no key that loads code: a `plugin:` key is an error, and a planner named in the scene is
    // looked up by name only (a library path is just an unknown planner name).
    fs::path dir = makeTempDir();
    fs::copy_file(kThirdParty, dir / "libthirdparty_planner.so");
    const std::string head =
        "name: p\nrobot: {point: 2}\nbounds: {min: [0, 0], max: [1, 1]}\n"
        "start: {position: [0.1, 0.1]}\ngoal: {position: [0.9, 0.9]}\n";
    std::ofstream(dir / "a.yaml") << head << "plugin: " << (dir / "libthirdparty_planner.so").string() << "\n";
    EXPECT_THROW(pathlab::core::loadScene(dir / "a.yaml"), pathlab::core::Error);
    std::ofstream(dir / "b.yaml") << head << "planning: {planner: " << (dir / "libthirdparty_planner.so").string()
                                  << "}\n";
    try
    {
        pathlab::core::PlanningProblem::load(dir / "b.yaml");
        ADD_FAILURE() << "a library path as planning.planner was accepted";
    }
    catch (const pathlab::core::Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("planning.planner: unknown planner"), std::string::npos) << e.what();
    }
    EXPECT_EQ(PlannerRegistry::global().find("StraightLine"), nullptr) << "the plugin was loaded";
}

TEST_F(PlannerRegistryTest, GlobalRegistryHasOmplAndPathLabPlanners)
{
    const PlannerRegistry &global = PlannerRegistry::global();
    EXPECT_EQ(&global, &PlannerRegistry::global());
    ASSERT_NE(global.find("RRTConnect"), nullptr);
    ASSERT_NE(global.find("AStar"), nullptr);
    EXPECT_EQ(global.find("AStar")->origin, PlannerOrigin::PathLab);
    EXPECT_EQ(global.find("RRTConnect")->origin, PlannerOrigin::Ompl);
    // Names are unique: the table is a map in all but type.
    auto names = global.names();
    std::sort(names.begin(), names.end());
    EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
}

}  // namespace

// ---- Issue 16, item 4: plugin tables are validated, plugin exceptions stop at the boundary, and plugins anyone
// may write are refused.

namespace
{

const fs::path kNullTable = PATHLAB_TEST_NULL_TABLE_PLUGIN;
const fs::path kThrowingEntry = PATHLAB_TEST_THROWING_ENTRY_PLUGIN;
const fs::path kThrowingAllocator = PATHLAB_TEST_THROWING_ALLOCATOR_PLUGIN;
const fs::path kEscapeName = PATHLAB_TEST_ESCAPE_NAME_PLUGIN;

ob::PlannerPtr allocateNone(const ob::SpaceInformationPtr &)
{
    return nullptr;
}

/// A table in this test program, checked as if the program were the plugin library: every address counts as
/// inside it, with @p room bytes to its end.
std::string problemOf(const PathlabPlannerPlugin &plugin, std::size_t room = 1 << 20)
{
    return pathlab::core::pluginTableProblem(plugin, [room](const void *p) { return p ? room : 0; });
}

}  // namespace

TEST(PluginTable, CountsPointersAndStringsAreChecked)
{
    const PathlabPlannerEntry good[] = {{"Good", "one line", &allocateNone}};
    EXPECT_EQ(problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 1, good, PATHLAB_PLUGIN_OMPL_VERSION}), "");
    EXPECT_EQ(problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 0, nullptr, PATHLAB_PLUGIN_OMPL_VERSION}), "")
        << "an empty plugin is harmless";
    EXPECT_EQ(problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 1000000, nullptr, PATHLAB_PLUGIN_OMPL_VERSION}),
              "its table says it has 1000000 planners (expected 0 to 1000)");
    EXPECT_EQ(problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", -1, good, PATHLAB_PLUGIN_OMPL_VERSION}),
              "its table says it has -1 planners (expected 0 to 1000)");
    EXPECT_EQ(problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 5, nullptr, PATHLAB_PLUGIN_OMPL_VERSION}),
              "its table says it has 5 planners but their list is NULL");
    EXPECT_EQ(problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 3, good, PATHLAB_PLUGIN_OMPL_VERSION},
                        sizeof(PathlabPlannerEntry)),
              "its list of 3 planners does not lie inside the library");
    const PathlabPlannerEntry noName[] = {{nullptr, "", &allocateNone}};
    EXPECT_EQ(problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 1, noName, PATHLAB_PLUGIN_OMPL_VERSION}),
              "planner 1 has no name (NULL)");
    const PathlabPlannerEntry noAllocator[] = {{"A", "", nullptr}};
    EXPECT_EQ(problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 1, noAllocator, PATHLAB_PLUGIN_OMPL_VERSION}),
              "planner 1 ('A') has no allocator (NULL)");
    const PathlabPlannerEntry slash[] = {{"../x", "", &allocateNone}};
    EXPECT_NE(
        problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 1, slash, PATHLAB_PLUGIN_OMPL_VERSION}).find("path separator"),
        std::string::npos);
    const std::string longName(300, 'n');
    const PathlabPlannerEntry tooLong[] = {{longName.c_str(), "", &allocateNone}};
    EXPECT_EQ(problemOf({PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 1, tooLong, PATHLAB_PLUGIN_OMPL_VERSION}),
              "planner 1's name is not a string of at most 100 bytes");
    // A string running to the end of the library without a NUL is not read past it.
    const char unterminated[4] = {'a', 'b', 'c', 'd'};
    const PathlabPlannerEntry runsOff[] = {{"A", unterminated, &allocateNone}};
    EXPECT_EQ(pathlab::core::pluginTableProblem(
                  {PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 1, runsOff, PATHLAB_PLUGIN_OMPL_VERSION},
                  [&](const void *p) -> std::size_t { return p == unterminated ? 4 : (p ? 4096 : 0); }),
              "planner 1's description is not a string of at most 1000 bytes");
    // Pointers outside the library are refused before they are followed.
    EXPECT_EQ(pathlab::core::pluginTableProblem(
                  {PATHLAB_PLUGIN_ABI_VERSION, "p", "1", 1, good, PATHLAB_PLUGIN_OMPL_VERSION},
                  [&](const void *p) -> std::size_t { return p == static_cast<const void *>(good) ? 4096 : 0; }),
              "its pluginName points outside the plugin library");
}

TEST_F(PlannerRegistryTest, MillionPlannersAndANullListAreRefusedNotRead)
{
    PlannerRegistry registry;
    const std::size_t count = registry.planners().size();
    EXPECT_FALSE(registry.loadPlugin(kNullTable));
    const auto errors = errorsFor(registry, kNullTable);
    ASSERT_EQ(errors.size(), 1u) << describeErrors(registry);
    EXPECT_EQ(errors[0].message, "invalid plugin table: its table says it has 1000000 planners (expected 0 to 1000)");
    EXPECT_EQ(registry.planners().size(), count);
}

TEST_F(PlannerRegistryTest, EntryPointThatThrowsIsReportedAndSkipped)
{
    PlannerRegistry registry;
    EXPECT_FALSE(registry.loadPlugin(kThrowingEntry));
    const auto errors = errorsFor(registry, kThrowingEntry);
    ASSERT_EQ(errors.size(), 1u) << describeErrors(registry);
    EXPECT_EQ(errors[0].message, "its entry point threw (plugins must not throw): entry point exploded");
    EXPECT_EQ(registry.find("NeverRegistered"), nullptr);
}

TEST_F(PlannerRegistryTest, AllocatorThatThrowsIsStoppedAtTheBoundary)
{
    PlannerRegistry registry;
    ASSERT_TRUE(registry.loadPlugin(kThrowingAllocator)) << describeErrors(registry);
    try
    {
        registry.allocate("ThrowingPlanner", unitSquare());
        FAIL() << "no error";
    }
    catch (const pathlab::core::Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("planner 'ThrowingPlanner' from "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(": its allocator threw (plugins must not throw): allocator exploded"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(PlannerRegistryTest, PlannerNameWithATerminalEscapeIsRefused)
{
    PlannerRegistry registry;
    EXPECT_FALSE(registry.loadPlugin(kEscapeName));
    const auto errors = errorsFor(registry, kEscapeName);
    ASSERT_EQ(errors.size(), 1u) << describeErrors(registry);
    EXPECT_NE(errors[0].message.find("invalid plugin table: planner 1's name 'Evil\\x1b[31m' holds an escape"),
              std::string::npos)
        << errors[0].message;
}

TEST_F(PlannerRegistryTest, PluginWritableByEveryUserIsRefusedUnlessAllowed)
{
    const fs::path dir = makeTempDir();
    const fs::path copy = dir / "libthirdparty_copy.so";
    fs::copy_file(kThirdParty, copy);
    fs::permissions(copy, fs::perms::others_write, fs::perm_options::add);
    {
        PlannerRegistry registry;
        EXPECT_FALSE(registry.loadPlugin(copy));
        const auto errors = errorsFor(registry, copy);
        ASSERT_EQ(errors.size(), 1u) << describeErrors(registry);
        EXPECT_NE(errors[0].message.find("plugin file " + copy.string() + " is writable by every user (mode 0"),
                  std::string::npos)
            << errors[0].message;
        EXPECT_NE(errors[0].message.find("set PATHLAB_ALLOW_WRITABLE_PLUGINS=1 to load it anyway"), std::string::npos);
        EXPECT_EQ(registry.find("StraightLine"), nullptr);
    }
    setenv("PATHLAB_ALLOW_WRITABLE_PLUGINS", "1", 1);
    PlannerRegistry allowed;
    const bool loaded = allowed.loadPlugin(copy);
    unsetenv("PATHLAB_ALLOW_WRITABLE_PLUGINS");
    EXPECT_TRUE(loaded) << describeErrors(allowed);
    EXPECT_NE(allowed.find("StraightLine"), nullptr);
}

TEST_F(PlannerRegistryTest, PluginFolderWritableByEveryUserIsRefused)
{
    const fs::path dir = makeTempDir();
    fs::copy_file(kThirdParty, dir / "libthirdparty_copy.so");
    fs::permissions(dir, fs::perms::all | fs::perms::sticky_bit);  // like /tmp: anyone may add a library
    setenv("PATHLAB_PLUGIN_PATH", dir.c_str(), 1);
    PlannerRegistry discovered;
    discovered.discoverPlugins();
    const auto errors = errorsFor(discovered, dir);
    ASSERT_EQ(errors.size(), 1u) << describeErrors(discovered);
    EXPECT_NE(errors[0].message.find("plugin folder " + dir.string() + " is writable by every user (mode 1777)"),
              std::string::npos)
        << errors[0].message;
    EXPECT_EQ(discovered.find("StraightLine"), nullptr);
    // Loading the file by name checks its folder too.
    PlannerRegistry direct;
    EXPECT_FALSE(direct.loadPlugin(dir / "libthirdparty_copy.so"));
    ASSERT_EQ(direct.loadErrors().size(), 1u) << describeErrors(direct);
    EXPECT_NE(direct.loadErrors()[0].message.find("its folder " + dir.string() + " is writable by every user"),
              std::string::npos);
}
