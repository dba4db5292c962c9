#pragma once
/// @file
/// Marker of a MotionValidator whose answers are exact (ExactMotionValidator).

#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/**
   A MotionValidator that also derives from this class promises that checkMotion(a, b) is true only when every
   state on the straight motion from a to b (the space's interpolate()) is valid: no sampling, nothing between
   samples to miss. PathLab's best-first planners (AStar, WorkspaceAStar) then skip their `check_substeps` dense
   re-check, which could only agree with it. OccupancyGridMotionValidator (pathlab/planners/OccupancyGrid.h) is one.
*/
class PATHLAB_PLANNERS_EXPORT ExactMotionValidator
{
public:
    virtual ~ExactMotionValidator();

protected:
    ExactMotionValidator() = default;
    ExactMotionValidator(const ExactMotionValidator &) = default;
    ExactMotionValidator &operator=(const ExactMotionValidator &) = default;
};

}  // namespace pathlab::planners
