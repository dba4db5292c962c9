#include "pathlab/planners/ValidityCertifier.h"

namespace pathlab::planners
{

ValidityCertifier::~ValidityCertifier() = default;

}  // namespace pathlab::planners
