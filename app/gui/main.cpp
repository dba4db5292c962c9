// pathlab-gui [--select start|goal] [SCENE]: the PathLab desktop app (docs/gui.md). --select opens with the start
// or goal selected (docs/screenshots.sh uses it).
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
    QStringList args = QApplication::arguments();
    args.removeFirst();
    using Kind = pathlab::gui::Selection::Kind;
    Kind select = Kind::None;
    bool usage = false;
    if (!args.isEmpty() && args[0] == QLatin1String("--select"))
    {
        const QString what = args.size() >= 2 ? args[1] : QString();
        select = what == QLatin1String("start") ? Kind::Start : Kind::Goal;
        usage = what != QLatin1String("start") && what != QLatin1String("goal");
        args = args.mid(2);
    }
    if (usage || args.size() > 1 || (args.size() == 1 && args[0].startsWith(QLatin1Char('-'))))
    {
        std::fprintf(stderr, "usage: pathlab-gui [--select start|goal] [SCENE]\n");
        return 2;
    }
    pathlab::gui::MainWindow window;
    window.show();
    // An autosave copy means the last session ended without saving: offer it before anything else.
    window.offerRecovery();
    if (window.document()->problem() == nullptr && !window.openStartupScene(args.isEmpty() ? QString() : args[0]))
        return 3;
    if (select != Kind::None)
        window.select({select});
    return QApplication::exec();
}
