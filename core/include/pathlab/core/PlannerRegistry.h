#pragma once
/// @file
/// Every planner PathLab can run, by name: OMPL 1.5.2's geometric planners, PathLab's own (from the
/// pathlab_planners plugin library) and planners from plugin libraries found at run time.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

struct PathlabPlannerPlugin;

namespace pathlab::core
{

/// The paper's Bézier method on a scene's own control points: the BezierPaper planner of pathlab_planners,
/// which configurePlanner() (Planning.h) gives the scene's `bezier.control_points`.
inline constexpr const char *kBezierPaperName = "BezierPaper";

/// Most planners one plugin table may list; a larger count is taken for a corrupt table.
inline constexpr int kMaxPluginPlanners = 1000;

/// The environment variable that, set to 1, lets PathLab load plugins whose file or folder every user may write
/// (refused otherwise, as ssh refuses a key others can read).
inline constexpr const char *kAllowWritablePluginsVariable = "PATHLAB_ALLOW_WRITABLE_PLUGINS";

/// Why the plugin table @p plugin (its ABI version already checked) cannot be used, or empty: a planner count
/// outside 0..kMaxPluginPlanners, a NULL or outside list, a NULL, over-long or unterminated string, a planner
/// name that is not a valid planner label (Names.h), a NULL allocator, or any pointer outside the plugin
/// library. @p bytesInLibrary(address) gives the bytes from an address to the end of the library's loaded
/// segment that holds it, 0 when none does; the loader asks the dynamic linker.
std::string pluginTableProblem(const PathlabPlannerPlugin &plugin,
                               const std::function<std::size_t(const void *)> &bytesInLibrary);

/// Where a planner comes from.
enum class PlannerOrigin
{
    Ompl,     ///< OMPL's own
    PathLab,  ///< the pathlab_planners library PathLab ships
    Plugin    ///< a plugin library found at run time
};

/// How to make one planner.
struct PlannerFactory
{
    std::string name;  ///< OMPL's planner name ("RRTConnect") or the plugin's
    std::string description;
    PlannerOrigin origin = PlannerOrigin::Ompl;
    std::string library;  ///< plugin library path (Plugin and PathLab origins)
    std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)> allocate;
};

/// A plugin library that could not be used, with the loader's message.
struct PluginLoadError
{
    std::filesystem::path library;
    std::string message;
};

/// Name-to-allocator table: a table, not a chain of string comparisons.
class PlannerRegistry
{
public:
    /// OMPL's planners and PathLab's own; plugins are added by discoverPlugins().
    PlannerRegistry();

    /// The registry with plugins discovered from PathLab's library folder and PATHLAB_PLUGIN_PATH; built once.
    static const PlannerRegistry &global();

    const std::vector<PlannerFactory> &planners() const
    {
        return planners_;
    }
    /// nullptr when no planner has that name.
    const PlannerFactory *find(const std::string &name) const;
    /// Allocates @p name for @p si. @throws Error "unknown planner 'X'" listing the known names.
    ompl::base::PlannerPtr allocate(const std::string &name, const ompl::base::SpaceInformationPtr &si) const;
    std::vector<std::string> names() const;

    /// Loads one plugin library; returns false and records the reason in loadErrors() on failure.
    bool loadPlugin(const std::filesystem::path &library);
    /// Scans PathLab's own library folder and every folder of PATHLAB_PLUGIN_PATH (colon-separated)
    /// for plugin libraries (`libpathlab_*.so` in the own folder, any `*.so` in the named folders).
    /// Never the current directory, never a scene file's folder: empty entries are ignored and relative
    /// entries are not searched but reported in loadErrors().
    void discoverPlugins();
    const std::vector<PluginLoadError> &loadErrors() const
    {
        return errors_;
    }

    /// Folders discoverPlugins() searches, in order.
    static std::vector<std::filesystem::path> pluginSearchPath();

private:
    void add(PlannerFactory factory);
    std::vector<PlannerFactory> planners_;
    std::vector<PluginLoadError> errors_;
    std::vector<std::filesystem::path> loaded_;
};

}  // namespace pathlab::core
