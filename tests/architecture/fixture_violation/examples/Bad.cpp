// Fixture: an example that includes core. check_includes.sh must reject it.
#include "pathlab/core/Scene.h"
