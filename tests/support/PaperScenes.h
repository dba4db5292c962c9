#pragma once
/// @file
/// The paper's scene files in the source tree, for tests that plan on them.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace pathlab::test
{

/// scenes/paper/@p name.yaml.
inline std::filesystem::path paperScene(const std::string &name)
{
    return std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes/paper" / (name + ".yaml");
}

/// Every scenes/paper/*.yaml, sorted.
inline std::vector<std::filesystem::path> paperScenes()
{
    std::vector<std::filesystem::path> out;
    for (const auto &entry :
         std::filesystem::directory_iterator(std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes/paper"))
        if (entry.path().extension() == ".yaml")
            out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace pathlab::test
