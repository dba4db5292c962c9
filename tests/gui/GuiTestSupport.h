#pragma once
// Shared by the GUI tests: isolated settings and autosave location, paper scene paths, a temporary folder.
#include <filesystem>
#include <string>

#include <QtCore/QSettings>
#include <QtCore/QStandardPaths>
#include <QtCore/QTemporaryDir>
#include <QtWidgets/QApplication>

#include "Viewport.h"

namespace pathlab::gui::test {

inline std::filesystem::path paperScene(const std::string &name)
{
    return std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes" / "paper" / (name + ".yaml");
}

inline std::filesystem::path testData(const std::string &name)
{
    return std::filesystem::path(PATHLAB_TEST_DATA_DIR) / name;
}

/// Settings, recent files and the autosave copy go to QStandardPaths' test locations, cleared first, so a
/// test never sees (or changes) a user's settings and tests do not see each other's.
inline void isolateSettings()
{
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName(QStringLiteral("PathLabTest"));
    QApplication::setApplicationName(QStringLiteral("pathlab-gui-test"));
    QSettings().clear();
}

}  // namespace pathlab::gui::test

/// main() for a GUI test: the GL 3.3 core default format before the application, as pathlab-gui does.
#define PATHLAB_GUI_TEST_MAIN(TestClass)                          \
    int main(int argc, char **argv)                               \
    {                                                             \
        pathlab::gui::Viewport::installSurfaceFormat();           \
        QApplication app(argc, argv);                             \
        pathlab::gui::test::isolateSettings();                    \
        TestClass test;                                           \
        return QTest::qExec(&test, argc, argv);                   \
    }
