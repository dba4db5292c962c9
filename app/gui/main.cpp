// pathlab-gui [SCENE]: the PathLab desktop app (docs/gui.md).
// Exit codes: 0 normal, 2 usage error, 3 no scene could be opened (not even a new one: the robot is missing).
#include <cstdio>

#include <QtWidgets/QApplication>

#include "MainWindow.h"
#include "Viewport.h"

int main(int argc, char **argv)
{
    // The renderer needs an OpenGL 3.3 core context: the default format must be set before the application.
    pathlab::gui::Viewport::installSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("PathLab"));
    QApplication::setApplicationName(QStringLiteral("pathlab-gui"));
    QApplication::setApplicationVersion(QStringLiteral("0.1.0"));
    const QStringList args = QApplication::arguments();
    if (args.size() > 2 || (args.size() == 2 && args[1].startsWith(QLatin1Char('-'))))
    {
        std::fprintf(stderr, "usage: pathlab-gui [SCENE]\n");
        return 2;
    }
    pathlab::gui::MainWindow window;
    window.show();
    // An autosave copy means the last session ended without saving: offer it before anything else.
    window.offerRecovery();
    if (window.document()->problem() == nullptr && !window.openStartupScene(args.size() == 2 ? args[1] : QString()))
        return 3;
    return QApplication::exec();
}
