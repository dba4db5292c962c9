#pragma once
// Shared by the GUI tests: isolated settings and autosave location, paper scene paths, a temporary folder.
#include <filesystem>
#include <string>

#include <QtCore/QSettings>
#include <QtCore/QStandardPaths>
#include <QtCore/QTemporaryDir>
#include <QtWidgets/QApplication>

#include "Viewport.h"

namespace pathlab::gui::test
{

inline std::filesystem::path paperScene(const std::string &name)
{
    return std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes" / "paper" / (name + ".yaml");
}

inline std::filesystem::path testData(const std::string &name)
{
    return std::filesystem::path(PATHLAB_TEST_DATA_DIR) / name;
}

/// Settings, recent files and the autosave copy go to a fresh folder of this process (XDG_CONFIG_HOME,
/// XDG_DATA_HOME), so a test never sees or changes a user's settings, and test programs running at the same
/// time (ctest -j, two checkouts) never see each other's.
inline void isolateSettings()
{
    static QTemporaryDir home;
    qputenv("XDG_CONFIG_HOME", (home.path() + QStringLiteral("/config")).toLocal8Bit());
    qputenv("XDG_DATA_HOME", (home.path() + QStringLiteral("/data")).toLocal8Bit());
    qputenv("XDG_CACHE_HOME", (home.path() + QStringLiteral("/cache")).toLocal8Bit());
    QApplication::setOrganizationName(QStringLiteral("PathLabTest"));
    QApplication::setApplicationName(QStringLiteral("pathlab-gui-test"));
    QSettings().clear();
}

}  // namespace pathlab::gui::test

/// main() for a GUI test: the GL 3.3 core default format before the application, as pathlab-gui does.
#define PATHLAB_GUI_TEST_MAIN(TestClass)                \
    int main(int argc, char **argv)                     \
    {                                                   \
        pathlab::gui::Viewport::installSurfaceFormat(); \
        QApplication app(argc, argv);                   \
        pathlab::gui::test::isolateSettings();          \
        TestClass test;                                 \
        return QTest::qExec(&test, argc, argv);         \
    }
