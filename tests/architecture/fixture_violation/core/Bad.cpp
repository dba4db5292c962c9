// Fixture: core code that includes Qt. check_includes.sh must reject it.
#include <QWidget>
