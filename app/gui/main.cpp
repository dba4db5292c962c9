// pathlab-gui [SCENE]: the PathLab desktop app.
#include <cstdio>
#include <filesystem>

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
    pathlab::gui::MainWindow window;
    window.show();
    const QStringList args = QApplication::arguments();
    if (args.size() > 2)
    {
        std::fprintf(stderr, "usage: pathlab-gui [SCENE]\n");
        return 2;
    }
    bool opened = false;
    if (args.size() == 2)
        opened = window.openFile(args[1].toStdString());
    if (!opened)
    {
        window.offerRecovery();
        if (window.document()->problem() == nullptr)
        {
            const auto first = pathlab::gui::scenesFolder() / "paper" / "bezier_case1.yaml";
            if (!std::filesystem::exists(first) || !window.openFile(first))
                window.document()->newScene();
        }
    }
    return QApplication::exec();
}
