// Placeholder so the library has a translation unit until the planners land (issue 3).
#include "pathlab/planners/Plugin.h"
