#include "pathlab/planners/BezierFailure.h"

namespace pathlab::planners
{

const char *toString(BezierFailureKind kind)
{
    switch (kind)
    {
        case BezierFailureKind::None:
            return "none";
        case BezierFailureKind::InvalidInput:
            return "invalid input";
        case BezierFailureKind::StartMismatch:
            return "start mismatch";
        case BezierFailureKind::GoalMismatch:
            return "goal mismatch";
        case BezierFailureKind::Collision:
            return "collision";
        case BezierFailureKind::OutOfBounds:
            return "out of bounds";
        case BezierFailureKind::InvalidMotion:
            return "invalid motion";
        case BezierFailureKind::Unreachable:
            return "unreachable";
        case BezierFailureKind::BranchJump:
            return "branch jump";
        case BezierFailureKind::Timeout:
            return "timeout";
        case BezierFailureKind::NoPath:
            return "no path";
    }
    return "unknown";
}

BezierFailureReporter::~BezierFailureReporter() = default;

}  // namespace pathlab::planners
