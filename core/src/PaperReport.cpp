#include "pathlab/core/PaperReport.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ComparisonFormat.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/RunStatistics.h"

namespace pathlab::core
{

namespace
{

/// Builds the section: the Table 4 rows, then one paragraph per conclusion.
class PaperReport
{
public:
    PaperReport(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                const std::vector<RunRecord> &records, const PaperTable4 &table4)
      : spec_(spec), sceneNames_(sceneNames), table4_(table4), byCell_(groupRuns(records))
    {
    }

    std::string markdown()
    {
        writeTable();
        md_ << "### Do the paper's conclusions hold?\n\n";
        const std::string bezier = labelOf("Bezier");
        // The paper's A* is the workspace formulation; the joint-space lattice A* is judged too when it ran.
        std::vector<std::string> astars;
        for (const char *name : {"WorkspaceAStar", "AStar"})
            if (!labelOf(name).empty())
                astars.push_back(labelOf(name));
        if (astars.empty())
            astars.push_back({});
        for (const std::string &astar : astars)
        {
            writeNearShortest(astar);
            writeSmoother(astar, bezier);
            writeFasterToTraverse(astar, bezier);
        }
        writePaperCurves();
        md_ << "\n";
        return md_.str();
    }

private:
    /// Quartiles of @p metric over the solved runs (planning time: over all runs) of one scene and label.
    Quartiles median(const std::string &scene, const std::string &label, const std::string &metric) const
    {
        auto it = byCell_.find({scene, label});
        if (it == byCell_.end())
            return Quartiles{};
        return quartiles(metricValues(it->second, metric, metric != "time"));
    }

    std::string solvedShare(const std::string &scene, const std::string &label) const
    {
        auto it = byCell_.find({scene, label});
        if (it == byCell_.end())
            return "not run";
        std::size_t solved = 0;
        for (const RunRecord *r : it->second)
            solved += r->solved() ? 1 : 0;
        return std::to_string(solved) + "/" + std::to_string(it->second.size());
    }

    bool has(const std::string &scene) const
    {
        return std::find(sceneNames_.begin(), sceneNames_.end(), scene) != sceneNames_.end();
    }

    /// The label of the first configuration of registry planner @p planner, or empty.
    std::string labelOf(const std::string &planner) const
    {
        for (const PlannerConfig &p : spec_.planners)
            if (p.planner == planner)
                return p.label;
        return {};
    }

    /// The smallest median of @p metric on @p scene among the labels other than @p exclude (and who has it).
    double bestOther(const std::string &scene, const std::string &metric, const std::string &exclude,
                     std::string *who) const
    {
        double best = std::numeric_limits<double>::infinity();
        for (const PlannerConfig &p : spec_.planners)
        {
            if (p.label == exclude)
                continue;
            Quartiles q = median(scene, p.label, metric);
            if (q.count && q.median < best)
            {
                best = q.median;
                *who = p.label;
            }
        }
        return best;
    }

    void writeTable()
    {
        md_ << "## The paper's Table 4 beside PathLab\n\n";
        md_ << "The paper reports, per case, the time taken and the elapsed time for the robot to go from start to "
               "target with its A* and Bezier methods. PathLab reports the planning time and the traversal time of "
               "the planned path timed under the 5250's joint velocity and acceleration limits (A* rows: the planar "
               "A* case and its arm variant; Bezier rows: the Bezier case). Medians over the solved runs.\n\n";
        md_ << "| case | method | paper: time taken (s) | paper: elapsed (s) | scene | PathLab planner | solved | "
               "planning time (s) | traversal time (s) | path length | smoothness |\n";
        md_ << "|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const PaperCase &c : table4_.cases)
        {
            const std::string n = std::to_string(c.number);
            for (const PlannerConfig &p : spec_.planners)
            {
                const bool astarLike = p.planner == "AStar" || p.planner == "WorkspaceAStar";
                const bool bezierLike = p.planner == "Bezier";
                if (astarLike)
                {
                    writeRow(c, "A*", c.astarTaken, c.astarElapsed, "astar_case" + n, p.label);
                    writeRow(c, "A*", c.astarTaken, c.astarElapsed, "astar_case" + n + "_arm", p.label);
                }
                if (bezierLike)
                    writeRow(c, "Bezier", c.bezierTaken, c.bezierElapsed, "bezier_case" + n, p.label);
                if (p.planner == kBezierPaperName)
                    writeRow(c, "Bezier (the paper's curve)", c.bezierTaken, c.bezierElapsed, "bezier_case" + n,
                             p.label);
            }
            for (const PlannerConfig &p : spec_.planners)
                if (p.planner != "AStar" && p.planner != "WorkspaceAStar" && p.planner != "Bezier" &&
                    p.planner != kBezierPaperName)
                    writeRow(c, "OMPL", std::nan(""), std::nan(""), "bezier_case" + n, p.label);
        }
        md_ << "\n";
    }

    void writeRow(const PaperCase &c, const char *method, double taken, double elapsed, const std::string &scene,
                  const std::string &label)
    {
        if (!has(scene))
            return;
        const bool arm = scene.rfind("bezier", 0) == 0 || scene.find("_arm") != std::string::npos;
        // One metric for both: a point robot's joint space is its position, so its joint path length is in m.
        const Quartiles length = median(scene, label, "joint path length");
        std::ostringstream l;
        if (length.count)
            l << std::fixed << std::setprecision(3) << length.median << (arm ? " rad" : " m");
        else
            l << "–";
        auto paperValue = [](double v)
        {
            return std::isfinite(v) ? formatNumber(v) : std::string("–");
        };
        md_ << "| " << c.number << " | " << method << " | " << paperValue(taken) << " | " << paperValue(elapsed)
            << " | " << scene << " | " << label << " | " << solvedShare(scene, label) << " | "
            << quartileCell(median(scene, label, "time"), 4) << " | "
            << quartileCell(median(scene, label, "traversal time"), 2) << " | " << l.str() << " | "
            << quartileCell(median(scene, label, "resampled smoothness"), 4) << " |\n";
    }

    static std::string named(const std::string &astar)
    {
        return astar.empty() ? std::string("none") : astar;
    }

    // 1. A* near-shortest.
    void writeNearShortest(const std::string &astar)
    {
        md_ << "- **A* gives near-shortest paths** (A* = " << named(astar) << "). ";
        std::ostringstream detail;
        int near = 0, cases = 0;
        for (const PaperCase &c : table4_.cases)
        {
            const std::string scene = "astar_case" + std::to_string(c.number);
            if (!has(scene) || astar.empty())
                continue;
            Quartiles a = median(scene, astar, "joint path length");
            std::string who;
            double other = bestOther(scene, "joint path length", astar, &who);
            if (!a.count)
                continue;
            ++cases;
            const bool isNear = a.median <= 1.01 * other || !std::isfinite(other);
            near += isNear ? 1 : 0;
            detail << "case " << c.number << ": A* " << std::fixed << std::setprecision(4) << a.median
                   << " m, shortest other " << (std::isfinite(other) ? shortNumber(other) + " m (" + who + ")" : "none")
                   << "; ";
        }
        if (cases == 0)
            md_ << "Not measured (AStar or the planar A* scenes were not run).\n";
        else
            md_ << (near == cases ? "Holds" : "Does not hold everywhere") << ": in " << near << " of " << cases
                << " planar cases A*'s median path is within 1% of the shortest median of all planners ("
                << listed(detail) << ").\n";
    }

    /// Calls @p each(scene, a, b) with the quartiles of @p metric of @p astar and @p bezier on every scene where
    /// both have solved runs; returns how many there are.
    template <typename Each>
    int forScenesBothSolved(const std::string &astar, const std::string &bezier, const std::string &metric,
                            Each each) const
    {
        if (astar.empty() || bezier.empty())
            return 0;
        int cases = 0;
        for (const std::string &scene : sceneNames_)
        {
            const Quartiles a = median(scene, astar, metric);
            const Quartiles b = median(scene, bezier, metric);
            if (!a.count || !b.count)
                continue;
            ++cases;
            each(scene, a, b);
        }
        return cases;
    }

    // 2. Bezier smoother than A*.
    void writeSmoother(const std::string &astar, const std::string &bezier)
    {
        md_ << "- **Bezier paths are smoother than A*'s** (A* = " << named(astar) << "). ";
        std::ostringstream detail;
        int smoother = 0;
        const int cases = forScenesBothSolved(astar, bezier, "resampled smoothness",
                                              [&](const std::string &scene, const Quartiles &a, const Quartiles &b)
                                              {
                                                  smoother += b.median < a.median ? 1 : 0;
                                                  Quartiles ca = median(scene, astar, "peak curvature");
                                                  Quartiles cb = median(scene, bezier, "peak curvature");
                                                  detail << scene << ": Bezier " << shortNumber(b.median) << " vs A* "
                                                         << shortNumber(a.median);
                                                  if (ca.count && cb.count)
                                                      detail << ", peak tool-path curvature " << shortNumber(cb.median)
                                                             << " vs " << shortNumber(ca.median) << " 1/m";
                                                  detail << "; ";
                                              });
        if (cases == 0)
            md_ << "Not measured (no scene where both solved).\n";
        else
            md_ << (smoother == cases ? "Holds" : (smoother == 0 ? "Does not hold" : "Holds only partly"))
                << ": Bezier's "
                << "median OMPL smoothness (lower is smoother) is lower in " << smoother << " of " << cases
                << " scenes where both solved (" << listed(detail) << ").\n";
    }

    // 3. Traversal time.
    void writeFasterToTraverse(const std::string &astar, const std::string &bezier)
    {
        md_ << "- **A* paths are faster to traverse than Bezier paths** (the paper's Table 4; A* = " << named(astar)
            << "). ";
        std::ostringstream detail;
        int faster = 0;
        const int cases = forScenesBothSolved(astar, bezier, "traversal time",
                                              [&](const std::string &scene, const Quartiles &a, const Quartiles &b)
                                              {
                                                  faster += a.median < b.median ? 1 : 0;
                                                  detail << scene << ": A* " << shortNumber(a.median) << " s vs Bezier "
                                                         << shortNumber(b.median) << " s; ";
                                              });
        if (cases == 0)
            md_ << "Not measured.\n";
        else
            md_ << "A* is faster in " << faster << " of " << cases << " scenes where both solved (" << listed(detail)
                << "). The paper's gap (A* 0.5-1.7 s against Bezier 73-158 s of elapsed time) is far larger than "
                   "anything a path's geometry explains under the same joint limits: it reflects the paper's "
                   "implementation (its Bezier method moved the arm through 100s of IK points), not the methods.\n";
    }

    // 4. The paper's own curves.
    void writePaperCurves()
    {
        std::string paperLabel;
        for (const PlannerConfig &p : spec_.planners)
            if (p.planner == kBezierPaperName || p.label == kBezierPaperName)
                paperLabel = p.label;
        md_ << "- **Are the paper's own Bezier curves collision-free for the arm?** ";
        if (paperLabel.empty())
        {
            md_ << "Not measured (" << kBezierPaperName << " was not run).\n";
            return;
        }
        std::ostringstream detail;
        int free = 0, cases = 0;
        for (const PaperCase &c : table4_.cases)
        {
            const std::string scene = "bezier_case" + std::to_string(c.number);
            auto it = byCell_.find({scene, paperLabel});
            if (it == byCell_.end())
                continue;
            ++cases;
            bool ok = !it->second.empty() && it->second.front()->solved();
            free += ok ? 1 : 0;
            detail << "case " << c.number << ": ";
            if (ok)
                detail << "collision-free";
            else if (it->second.empty())
                detail << "not run";
            else
            {
                const RunRecord &r = *it->second.front();
                auto failure = r.properties.find("failure STRING");
                detail << (failure != r.properties.end() && !failure->second.empty() ? failure->second :
                                                                                       std::string("no valid path"));
            }
            detail << "; ";
        }
        md_ << free << " of " << cases << " (" << listed(detail)
            << "). The curve is deterministic, so one run decides; a failure gives the planner's own account: the "
               "curve-parameter interval and the colliding links and obstacles.\n";
    }

    const ComparisonSpec &spec_;
    const std::vector<std::string> &sceneNames_;
    const PaperTable4 &table4_;
    const RunsByCell byCell_;
    std::ostringstream md_;
};

}  // namespace

std::string paperReportMarkdown(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                                const std::vector<RunRecord> &records, const PaperTable4 &table4)
{
    return PaperReport(spec, sceneNames, records, table4).markdown();
}

}  // namespace pathlab::core
