// Fixture: app code that includes FCL. check_includes.sh must reject it.
#include <fcl/fcl.h>
