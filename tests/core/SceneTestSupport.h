#pragma once
/// @file
/// Shared by the scene-file tests (test_scene_reader, test_scene_writer, test_moveit_import,
/// test_scene_geometry): test data paths, a temporary folder, the message of an expected Error, the one-line
/// error assertions, and the emit → parse round trip.

#include <gtest/gtest.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Scene.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::test
{

namespace fs = std::filesystem;
using namespace pathlab::core;

inline constexpr double kPi = 3.14159265358979323846;

inline const fs::path kData = fs::path(PATHLAB_TEST_DATA_DIR) / "scenes";
inline const fs::path kSource = fs::path(PATHLAB_SOURCE_DIR);

inline std::string readFile(const fs::path &p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline void writeFile(const fs::path &p, const std::string &text)
{
    std::ofstream out(p, std::ios::binary);
    out << text;
}

/// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir
{
public:
    TempDir()
    {
        static int counter = 0;
        path_ = fs::temp_directory_path() /
                ("pathlab_scene_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path &path() const
    {
        return path_;
    }

private:
    fs::path path_;
};

/// The message of the Error that @p action throws; fails the test when it throws nothing or another type.
template <class Action>
std::string errorOf(Action action, const std::string &what)
{
    try
    {
        action();
    }
    catch (const Error &e)
    {
        return e.what();
    }
    catch (const std::exception &e)
    {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return {};
    }
    ADD_FAILURE() << "no error " << what;
    return {};
}

/// The message of the Error that parsing @p yaml (named "bad.yaml") throws; fails the test when none is.
inline std::string parseError(const std::string &yaml)
{
    return errorOf([&] { parseScene(yaml, "bad.yaml", "/tmp"); }, "for:\n" + yaml);
}

/// The message of the Error that loading @p file throws.
inline std::string loadError(const fs::path &file)
{
    return errorOf([&] { loadScene(file); }, "loading " + file.string());
}

/// The message of the Error that importing the MoveIt file @p file throws.
inline std::string importError(const fs::path &file)
{
    return errorOf([&] { importMoveItScene(file); }, "importing " + file.string());
}

/// Error messages are exactly one line and start with the location.
#define EXPECT_ERROR(message, prefix)                                                                 \
    do                                                                                                \
    {                                                                                                 \
        const std::string m_ = (message);                                                             \
        EXPECT_EQ(m_.find('\n'), std::string::npos) << m_;                                            \
        EXPECT_EQ(m_.rfind(prefix, 0), 0u) << "message: " << m_ << "\nexpected prefix: " << (prefix); \
    } while (0)

#define EXPECT_CONTAINS(message, part)                            \
    EXPECT_NE(std::string(message).find(part), std::string::npos) \
        << "message: " << (message) << "\nexpected to contain: " << (part)

// A valid arm scene (mm/deg) that the bad-input tests alter one line at a time.
inline const std::string kArmHead =
    "name: t\n"
    "units: {length: mm, angle: deg}\n"
    "robot: {urdf: arm.urdf, tool_link: tcp}\n";

inline Scene parseText(const std::string &yaml, const fs::path &base = "/scenes")
{
    return parseScene(yaml, "test.yaml", base);
}

/// emit → parse gives an equal scene, and emitting again gives the same text (stable output).
inline void expectRoundTrip(const Scene &scene)
{
    const std::string text = emitScene(scene);
    const Scene again = parseScene(text, scene.sourceName.empty() ? "emitted.yaml" : scene.sourceName, scene.baseDir);
    EXPECT_TRUE(again == scene) << "round trip changed the scene; emitted:\n" << text;
    EXPECT_EQ(emitScene(again), text);
}

}  // namespace pathlab::test
