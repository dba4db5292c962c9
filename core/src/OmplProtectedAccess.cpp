#include "OmplProtectedAccess.h"

namespace pathlab::core
{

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
    return ExperimentLogWriter(setup, experiment).saveResultsToStream(out);
}

}  // namespace pathlab::core
