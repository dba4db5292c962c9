#include "pathlab/core/PlannerRegistry.h"

#include <dlfcn.h>
#include <link.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>

#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Names.h"
#include "pathlab/planners/Plugin.h"

namespace pathlab::core
{

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace
{

template <class P>
PlannerFactory stock(const char *name, const char *description)
{
    return {name,
            description,
            PlannerOrigin::Ompl,
            {},
            [](const ob::SpaceInformationPtr &si) -> ob::PlannerPtr
            {
                return std::make_shared<P>(si);
            }};
}

// BIT* and ABIT* default to their k-nearest variants, which OMPL names "kBITstar" and "kABITstar": constructed
// under the plain name, they rename themselves in every setup() with a warning.
template <class P>
PlannerFactory stockNamed(const char *name, const char *omplName, const char *description)
{
    return {name,
            description,
            PlannerOrigin::Ompl,
            {},
            [omplName](const ob::SpaceInformationPtr &si) -> ob::PlannerPtr
            {
                return std::make_shared<P>(si, omplName);
            }};
}

// OMPL 1.5.2's geometric planners that work on a plain SpaceInformation (planners that need extra inputs,
// such as TSRRT's task space or VFRRT's vector field, are left out).
std::vector<PlannerFactory> stockPlanners()
{
    return {
        stock<og::RRT>("RRT", "Rapidly-exploring Random Tree"),
        stock<og::RRTConnect>("RRTConnect", "Bidirectional RRT with greedy connection"),
        stock<og::RRTstar>("RRTstar", "Asymptotically optimal RRT"),
        stock<og::InformedRRTstar>("InformedRRTstar", "RRT* with informed sampling"),
        stock<og::SORRTstar>("SORRTstar", "Sorted informed RRT*"),
        stock<og::RRTsharp>("RRTsharp", "RRT#"),
        stock<og::RRTXstatic>("RRTXstatic", "RRTX for static environments"),
        stock<og::LazyRRT>("LazyRRT", "RRT with lazy collision checking"),
        stock<og::TRRT>("TRRT", "Transition-based RRT"),
        stock<og::BiTRRT>("BiTRRT", "Bidirectional transition-based RRT"),
        stock<og::LBTRRT>("LBTRRT", "Lower-bound tree RRT"),
        // Not LazyLBTRRT: OMPL 1.5.2's aborts the process (LPAstarOnGraph::removeEdge assertion) on some seeds,
        // e.g. `pathlab plan scenes/paper/astar_case1.yaml --planner LazyLBTRRT --time 0.04 --seed 4`.
        stock<og::PRM>("PRM", "Probabilistic roadmap"),
        stock<og::PRMstar>("PRMstar", "Asymptotically optimal PRM"),
        stock<og::LazyPRM>("LazyPRM", "PRM with lazy collision checking"),
        stock<og::LazyPRMstar>("LazyPRMstar", "Lazy asymptotically optimal PRM"),
        stock<og::SPARS>("SPARS", "Sparse roadmap spanner"),
        stock<og::SPARStwo>("SPARStwo", "Sparse roadmap spanner 2"),
        stock<og::KPIECE1>("KPIECE1", "Kinodynamic planning by interior-exterior cell exploration"),
        stock<og::BKPIECE1>("BKPIECE1", "Bidirectional KPIECE"),
        stock<og::LBKPIECE1>("LBKPIECE1", "Lazy bidirectional KPIECE"),
        stock<og::EST>("EST", "Expansive space trees"),
        stock<og::BiEST>("BiEST", "Bidirectional EST"),
        stock<og::ProjEST>("ProjEST", "EST with projections"),
        stock<og::SBL>("SBL", "Single-query bidirectional lazy planner"),
        stock<og::STRIDE>("STRIDE", "Search tree with resolution-independent density estimation"),
        stock<og::PDST>("PDST", "Path-directed subdivision tree"),
        stock<og::FMT>("FMT", "Fast marching tree"),
        stock<og::BFMT>("BFMT", "Bidirectional fast marching tree"),
        stockNamed<og::BITstar>("BITstar", "kBITstar", "Batch informed trees"),
        stockNamed<og::ABITstar>("ABITstar", "kABITstar", "Advanced batch informed trees"),
        stock<og::AITstar>("AITstar", "Adaptively informed trees"),
        stock<og::SST>("SST", "Stable sparse RRT"),
        stock<og::RLRT>("RLRT", "Range-limited random tree"),
        stock<og::BiRLRT>("BiRLRT", "Bidirectional range-limited random tree"),
        stock<og::CForest>("CForest", "Coupled forest of RRT* trees"),
    };
}

std::string libraryOf(const void *symbol)
{
    Dl_info info{};
    if (dladdr(symbol, &info) != 0 && info.dli_fname)
        return info.dli_fname;
    return {};
}

// True when @p symbol lies in the object @p handle was opened for (not in one of its dependencies).
bool definedIn(void *handle, const void *symbol)
{
    link_map *map = nullptr;
    Dl_info info{};
    if (dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || !map || dladdr(symbol, &info) == 0 || !info.dli_fname)
        return false;
    // Both names come from the loader's own record of the object, so equal objects have equal names.
    return map->l_name && std::strcmp(map->l_name, info.dli_fname) == 0;
}

std::vector<PlannerFactory> factoriesFrom(const PathlabPlannerPlugin &plugin, PlannerOrigin origin,
                                          const std::string &library)
{
    std::vector<PlannerFactory> out;
    for (int i = 0; i < plugin.plannerCount; ++i)
    {
        const PathlabPlannerEntry &entry = plugin.planners[i];
        if (!entry.name || !entry.allocate)
            continue;
        PathlabPlannerAllocator allocate = entry.allocate;
        const std::string name = entry.name;
        // Plugin.h forbids allocators to throw; one that does is stopped here, at the boundary, and named.
        out.push_back({name, entry.description ? entry.description : "", origin, library,
                       [allocate, name, library](const ob::SpaceInformationPtr &si)
                       {
                           try
                           {
                               return allocate(si);
                           }
                           catch (const std::exception &e)
                           {
                               throw Error("planner '" + name + "' from " + library +
                                           ": its allocator threw (plugins must not throw): " + e.what());
                           }
                           catch (...)
                           {
                               throw Error("planner '" + name + "' from " + library +
                                           ": its allocator threw (plugins must not throw)");
                           }
                       }});
    }
    return out;
}

/// Bytes from @p address to the end of the loaded segment of the object @p handle opened that holds it; 0 when
/// no segment of that object holds it (another library's memory, the heap, a wild pointer).
std::size_t bytesInObject(void *handle, const void *address)
{
    link_map *map = nullptr;
    if (address == nullptr || dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || map == nullptr)
        return 0;
    struct Search
    {
        const link_map *map;
        std::uintptr_t address;
        std::size_t bytes;
    } search{map, reinterpret_cast<std::uintptr_t>(address), 0};
    dl_iterate_phdr(
        [](dl_phdr_info *info, std::size_t, void *data) -> int
        {
            auto *s = static_cast<Search *>(data);
            if (info->dlpi_addr != s->map->l_addr || !info->dlpi_name || !s->map->l_name ||
                std::strcmp(info->dlpi_name, s->map->l_name) != 0)
                return 0;
            for (int i = 0; i < info->dlpi_phnum; ++i)
            {
                const ElfW(Phdr) &segment = info->dlpi_phdr[i];
                const std::uintptr_t start = info->dlpi_addr + segment.p_vaddr;
                if (segment.p_type == PT_LOAD && (segment.p_flags & PF_R) && s->address >= start &&
                    s->address < start + segment.p_memsz)
                    s->bytes = start + segment.p_memsz - s->address;
            }
            return 1;
        },
        &search);
    return search.bytes;
}

/// Why a permission makes a plugin unsafe to load, or empty: @p path (the file, or its folder) is writable by
/// every user, so anyone on the machine could put code there that PathLab would run.
std::string writableByOthers(const std::filesystem::path &path, const char *what)
{
    struct stat info
    {
    };
    if (::stat(path.c_str(), &info) != 0 || (info.st_mode & S_IWOTH) == 0)
        return {};
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(info.st_mode & 07777));
    return std::string(what) + " " + path.string() + " is writable by every user (mode " + mode +
           "), so anyone could replace the code PathLab would run; refused (chmod o-w it, or set " +
           kAllowWritablePluginsVariable + "=1 to load it anyway)";
}

bool writablePluginsAllowed()
{
    const char *allow = std::getenv(kAllowWritablePluginsVariable);
    return allow != nullptr && std::strcmp(allow, "1") == 0;
}

}  // namespace

std::string pluginTableProblem(const PathlabPlannerPlugin &plugin,
                               const std::function<std::size_t(const void *)> &bytesInLibrary)
{
    // Every pointer must point into the plugin itself (Plugin.h: static storage), so a wild one is refused before
    // it is followed, and every string must end within its limit inside it.
    auto string = [&](const char *text, std::size_t limit, const std::string &what) -> std::string
    {
        const std::size_t room = bytesInLibrary(text);
        if (room == 0)
            return what + " points outside the plugin library";
        const std::size_t length = strnlen(text, std::min(room, limit + 1));
        if (length > limit || length == room)
            return what + " is not a string of at most " + std::to_string(limit) + " bytes";
        return {};
    };
    if (plugin.plannerCount < 0 || plugin.plannerCount > kMaxPluginPlanners)
        return "its table says it has " + std::to_string(plugin.plannerCount) + " planners (expected 0 to " +
               std::to_string(kMaxPluginPlanners) + ")";
    if (plugin.plannerCount > 0 && plugin.planners == nullptr)
        return "its table says it has " + std::to_string(plugin.plannerCount) + " planners but their list is NULL";
    for (const char *field : {"pluginName", "version"})
    {
        const char *text = std::strcmp(field, "pluginName") == 0 ? plugin.pluginName : plugin.version;
        if (text != nullptr)
            if (std::string problem = string(text, kMaxNameBytes, field); !problem.empty())
                return "its " + problem;
    }
    if (plugin.plannerCount == 0)
        return {};
    const std::size_t tableBytes = sizeof(PathlabPlannerEntry) * static_cast<std::size_t>(plugin.plannerCount);
    if (bytesInLibrary(plugin.planners) < tableBytes)
        return "its list of " + std::to_string(plugin.plannerCount) + " planners does not lie inside the library";
    for (int i = 0; i < plugin.plannerCount; ++i)
    {
        const PathlabPlannerEntry &entry = plugin.planners[i];
        const std::string which = "planner " + std::to_string(i + 1);
        if (entry.name == nullptr)
            return which + " has no name (NULL)";
        if (std::string problem = string(entry.name, kMaxNameBytes, which + "'s name"); !problem.empty())
            return problem;
        if (std::string problem = plannerLabelProblem(entry.name); !problem.empty())
            return which + "'s name '" + terminalSafe(entry.name) + "' " + problem;
        if (entry.description != nullptr)
            if (std::string problem = string(entry.description, 1000, which + "'s description"); !problem.empty())
                return problem;
        if (entry.allocate == nullptr)
            return which + " ('" + std::string(entry.name) + "') has no allocator (NULL)";
        if (bytesInLibrary(reinterpret_cast<const void *>(entry.allocate)) == 0)
            return which + " ('" + std::string(entry.name) + "')'s allocator points outside the plugin library";
    }
    return {};
}

PlannerRegistry::PlannerRegistry()
{
    for (auto &factory : stockPlanners())
        add(std::move(factory));
    // PathLab's own planners come through the same entry point a run-time plugin exports.
    const PathlabPlannerPlugin *own = pathlab_planner_plugin();
    std::string library = libraryOf(reinterpret_cast<const void *>(&pathlab_planner_plugin));
    for (auto &factory : factoriesFrom(*own, PlannerOrigin::PathLab, library))
        add(std::move(factory));
    if (!library.empty())
        loaded_.push_back(std::filesystem::weakly_canonical(library));
}

const PlannerRegistry &PlannerRegistry::global()
{
    static const PlannerRegistry registry = []
    {
        PlannerRegistry r;
        r.discoverPlugins();
        return r;
    }();
    return registry;
}

void PlannerRegistry::add(PlannerFactory factory)
{
    auto existing = std::find_if(planners_.begin(), planners_.end(),
                                 [&](const PlannerFactory &f) { return f.name == factory.name; });
    if (existing != planners_.end())
    {
        errors_.push_back({factory.library, "planner '" + factory.name + "' is already provided by " +
                                                (existing->library.empty() ? "OMPL" : existing->library) +
                                                "; the later one is ignored"});
        return;
    }
    planners_.push_back(std::move(factory));
}

const PlannerFactory *PlannerRegistry::find(const std::string &name) const
{
    auto it = std::find_if(planners_.begin(), planners_.end(), [&](const PlannerFactory &f) { return f.name == name; });
    return it == planners_.end() ? nullptr : &*it;
}

std::vector<std::string> PlannerRegistry::names() const
{
    std::vector<std::string> out;
    for (const auto &f : planners_)
        out.push_back(f.name);
    return out;
}

ob::PlannerPtr PlannerRegistry::allocate(const std::string &name, const ob::SpaceInformationPtr &si) const
{
    const PlannerFactory *factory = find(name);
    if (!factory)
    {
        std::ostringstream known;
        for (std::size_t i = 0; i < planners_.size(); ++i)
            known << (i ? ", " : "") << planners_[i].name;
        throw Error("unknown planner '" + name + "' (known: " + known.str() + ")");
    }
    ob::PlannerPtr planner = factory->allocate(si);
    if (!planner)
        throw Error("planner '" + name + "' from " + factory->library + " could not be allocated");
    return planner;
}

namespace
{

std::string omplVersionText(int value)
{
    return std::to_string(value / 1000000) + "." + std::to_string(value / 1000 % 1000) + "." +
           std::to_string(value % 1000);
}

/// Why a plugin of the right ABI version cannot be used with this PathLab's OMPL, or "" (Plugin.h: its planners are
/// objects of OMPL's C++ classes, whose layout changes between OMPL releases).
std::string omplMismatch(const PathlabPlannerPlugin &plugin)
{
    if (plugin.omplVersion == PATHLAB_PLUGIN_OMPL_VERSION)
        return {};
    return "plugin built against OMPL " + omplVersionText(plugin.omplVersion) + ", this PathLab uses OMPL " +
           omplVersionText(PATHLAB_PLUGIN_OMPL_VERSION) + ": rebuild the plugin against OMPL " +
           omplVersionText(PATHLAB_PLUGIN_OMPL_VERSION);
}

}  // namespace

bool PlannerRegistry::loadPlugin(const std::filesystem::path &library)
{
    std::error_code ec;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(library, ec);
    if (std::find(loaded_.begin(), loaded_.end(), canonical) != loaded_.end())
        return true;
    // dlopen() treats a name without a slash as a library to search for (LD_LIBRARY_PATH, rpath, system
    // folders), not as a file; an absolute path makes it load exactly the file named.
    std::filesystem::path file = library.is_absolute() ? library : std::filesystem::absolute(library, ec);
    if (!writablePluginsAllowed())
        for (const std::string &problem :
             {writableByOthers(file, "plugin file"), writableByOthers(file.parent_path(), "its folder"),
              writableByOthers(canonical.parent_path(), "the folder of its target")})
            if (!problem.empty())
            {
                errors_.push_back({library, problem});
                return false;
            }
    // RTLD_LOCAL keeps a plugin's symbols to itself; RTLD_NOW reports missing symbols here, not mid-plan.
    void *handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle)
    {
        const char *message = dlerror();
        errors_.push_back({library, message ? message : "dlopen failed"});
        return false;
    }
    auto entry = reinterpret_cast<PathlabPlannerPluginFunction>(dlsym(handle, PATHLAB_PLUGIN_ENTRY_POINT));
    // dlsym() on a handle also searches the library's dependencies: a library that merely links
    // pathlab_planners would hand back pathlab_planners' own entry point. Only the library's own counts.
    if (entry && !definedIn(handle, reinterpret_cast<const void *>(entry)))
        entry = nullptr;
    if (!entry)
    {
        errors_.push_back(
            {library, std::string("not a PathLab plugin: no ") + PATHLAB_PLUGIN_ENTRY_POINT + " entry point"});
        dlclose(handle);
        return false;
    }
    // Plugin code runs from here on: an exception it throws is stopped at this boundary and the plugin skipped.
    const PathlabPlannerPlugin *plugin = nullptr;
    try
    {
        plugin = entry();
    }
    catch (const std::exception &e)
    {
        errors_.push_back({library, std::string("its entry point threw (plugins must not throw): ") + e.what()});
        return false;  // not closed: the exception's own code and data may live in the library
    }
    catch (...)
    {
        errors_.push_back({library, "its entry point threw (plugins must not throw)"});
        return false;
    }
    if (!plugin || bytesInObject(handle, plugin) < sizeof(PathlabPlannerPlugin))
    {
        errors_.push_back({library, plugin ? "its entry point returned a table outside the library" :
                                             "its entry point returned no table (NULL)"});
        dlclose(handle);
        return false;
    }
    if (plugin->abiVersion != PATHLAB_PLUGIN_ABI_VERSION)
    {
        errors_.push_back({library, "plugin ABI version " + std::to_string(plugin->abiVersion) +
                                        ", this PathLab needs " + std::to_string(PATHLAB_PLUGIN_ABI_VERSION)});
        dlclose(handle);
        return false;
    }
    const std::string problem =
        pluginTableProblem(*plugin, [handle](const void *address) { return bytesInObject(handle, address); });
    if (!problem.empty())
    {
        errors_.push_back({library, "invalid plugin table: " + problem});
        dlclose(handle);
        return false;
    }
    if (std::string mismatch = omplMismatch(*plugin); !mismatch.empty())
    {
        errors_.push_back({library, mismatch});
        dlclose(handle);
        return false;
    }
    // The library stays loaded for the life of the process: its planners' code must outlive them.
    for (auto &factory : factoriesFrom(*plugin, PlannerOrigin::Plugin, library.string()))
        add(std::move(factory));
    loaded_.push_back(canonical);
    return true;
}

std::vector<std::filesystem::path> PlannerRegistry::pluginSearchPath()
{
    std::vector<std::filesystem::path> out;
    std::string own = libraryOf(reinterpret_cast<const void *>(&pathlab_planner_plugin));
    if (!own.empty())
        out.push_back(std::filesystem::path(own).parent_path());
    if (const char *env = std::getenv("PATHLAB_PLUGIN_PATH"))
    {
        std::stringstream stream(env);
        std::string folder;
        while (std::getline(stream, folder, ':'))
            // An empty entry would mean the current directory, a relative one a folder under it: neither is
            // searched (discoverPlugins() reports the relative ones), so what loads never depends on the cwd.
            if (!folder.empty() && std::filesystem::path(folder).is_absolute())
                out.emplace_back(folder);
    }
    return out;
}

void PlannerRegistry::discoverPlugins()
{
    std::vector<std::filesystem::path> folders = pluginSearchPath();
    if (const char *env = std::getenv("PATHLAB_PLUGIN_PATH"))
    {
        std::stringstream stream(env);
        std::string folder;
        while (std::getline(stream, folder, ':'))
            if (!folder.empty() && std::filesystem::path(folder).is_relative())
                errors_.push_back({folder,
                                   "PATHLAB_PLUGIN_PATH entry is relative and was not searched: plugin "
                                   "folders must be absolute, so what loads does not depend on the "
                                   "current directory"});
    }
    for (std::size_t i = 0; i < folders.size(); ++i)
    {
        std::error_code ec;
        if (!std::filesystem::is_directory(folders[i], ec))
        {
            if (i > 0)
                errors_.push_back({folders[i], "PATHLAB_PLUGIN_PATH folder does not exist"});
            continue;
        }
        // Every *.so of a PATHLAB_PLUGIN_PATH folder is loaded: a folder anyone can add files to is refused whole.
        if (const std::string problem = writableByOthers(folders[i], "plugin folder");
            !problem.empty() && !writablePluginsAllowed())
        {
            errors_.push_back({folders[i], problem});
            continue;
        }
        std::vector<std::filesystem::path> candidates;
        for (const auto &entry : std::filesystem::directory_iterator(folders[i], ec))
        {
            const std::string file = entry.path().filename().string();
            bool shared = file.size() > 3 && file.compare(file.size() - 3, 3, ".so") == 0;
            bool ours = i > 0 || file.rfind("libpathlab_", 0) == 0;
            if (shared && ours && entry.is_regular_file(ec))
                candidates.push_back(entry.path());
        }
        std::sort(candidates.begin(), candidates.end());  // deterministic order
        for (const auto &library : candidates)
            loadPlugin(library);
    }
}

}  // namespace pathlab::core
