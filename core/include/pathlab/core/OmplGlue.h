#pragma once
/// @file
/// Convenience header: all of PathLab's OMPL glue. Each part has a header of its own: JointStateSpace.h (the
/// state space), FclStateValidityChecker.h, MotionValidators.h, Seeding.h (SeedScope), StopChecksScope.h.
/// Kept for the programs built against an installed PathLab that include it.

#include "pathlab/core/FclStateValidityChecker.h"
#include "pathlab/core/JointStateSpace.h"
#include "pathlab/core/MotionValidators.h"
#include "pathlab/core/Seeding.h"
#include "pathlab/core/StopChecksScope.h"

// The planners' interfaces that FclStateValidityChecker implements.

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/planners/CollisionDescriber.h"
#include "pathlab/planners/ValidityCertifier.h"
