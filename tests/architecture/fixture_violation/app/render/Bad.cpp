// Fixture: renderer code that includes OMPL. check_includes.sh must reject it.
#include <ompl/base/State.h>
