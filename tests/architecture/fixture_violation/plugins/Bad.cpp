// Fixture: a planner file that reaches into core. check_includes.sh must reject it.
#include "pathlab/core/RobotModel.h"
