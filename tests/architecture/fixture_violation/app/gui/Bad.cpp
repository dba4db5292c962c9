// Fixture: GUI code that includes OSMesa. check_includes.sh must reject it.
#include <GL/osmesa.h>
