#include "pathlab/planners/CollisionDescriber.h"

namespace pathlab::planners
{

CollisionDescriber::~CollisionDescriber() = default;

}  // namespace pathlab::planners
