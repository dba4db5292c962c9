#pragma once
// Saving over a file a person wrote: the new scene text merged into the old one, so that its comments, key
// order and the layout of every unchanged part survive (SceneWriteOptions::previousText). yaml-cpp drops
// comments, so the merge works on the text: top-level blocks and obstacle entries, each compared by the
// text the writer gives it.

#include <string>
#include <vector>

namespace pathlab::core::detail
{

/// One top-level key of an emitted scene and its whole text ("key: value\n", continuation lines included).
struct EmittedBlock
{
    std::string key;
    std::string text;
};

/// What the scene writer writes for a scene: its blocks in the documented order and, for block-style
/// obstacles, each entry alone ("  - {...}\n", in scene order).
struct EmittedScene
{
    std::vector<EmittedBlock> blocks;
    std::vector<std::string> obstacleEntries;
    std::vector<std::string> obstacleNames;  ///< parallel to obstacleEntries
};

/// @p next written over @p previousText. @p previous is what the writer gives for the scene @p previousText
/// holds (null when it holds none: then only its header comment is kept). A part is unchanged when its
/// emitted text is the same in @p previous and @p next: its original text is kept as it was.
std::string mergeSceneText(const std::string &previousText, const EmittedScene *previous, const EmittedScene &next);

}  // namespace pathlab::core::detail
