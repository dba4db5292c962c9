#include "OmplProtectedAccess.h"

#include <sstream>
#include <string>
#include <vector>

#include "pathlab/core/StatusWords.h"

namespace pathlab::core
{

namespace ob = ompl::base;

void clearPlannerProgressProperties(ompl::base::Planner &planner)
{
    // A member pointer formed through a derived class reaches the base's protected member of any Planner.
    struct Access : ompl::base::Planner
    {
        using ompl::base::Planner::plannerProgressProperties_;
    };
    (planner.*(&Access::plannerProgressProperties_)).clear();
}

namespace
{

class ExperimentLogWriter : public ompl::tools::Benchmark
{
public:
    ExperimentLogWriter(ompl::geometric::SimpleSetup &setup, const CompleteExperiment &experiment)
      : ompl::tools::Benchmark(setup, experiment.name)
    {
        exp_ = experiment;
    }
};

}  // namespace

bool saveBenchmarkLog(ompl::geometric::SimpleSetup &setup, const ompl::tools::Benchmark::CompleteExperiment &experiment,
                      std::ostream &out)
{
    // OMPL 1.5.2 names the status enum's values with PlannerStatus::asString(), which has no word for ABORT
    // ("Unknown status", like UNKNOWN): the log's enum line gets PathLab's word for it (StatusWords.h), so Planner
    // Arena shows "Abort", and each run's "outcome" property says why.
    std::ostringstream log;
    if (!ExperimentLogWriter(setup, experiment).saveResultsToStream(log))
        return false;
    std::istringstream lines(log.str());
    const std::string omplEnum = "status|" + ob::PlannerStatus(ob::PlannerStatus::UNKNOWN).asString();
    for (std::string line; std::getline(lines, line);)
    {
        if (line.rfind(omplEnum, 0) == 0)
        {
            std::vector<std::string> names;
            std::istringstream fields(line);
            for (std::string f; std::getline(fields, f, '|');)
                names.push_back(f);
            if (names.size() == static_cast<std::size_t>(ob::PlannerStatus::TYPE_COUNT) + 1)
                names[ob::PlannerStatus::ABORT + 1] = std::string(kAbortWord);
            line.clear();
            for (std::size_t i = 0; i < names.size(); ++i)
                line.append(i == 0 ? "" : "|").append(names[i]);
        }
        out << line << '\n';
    }
    return static_cast<bool>(out);
}

}  // namespace pathlab::core
