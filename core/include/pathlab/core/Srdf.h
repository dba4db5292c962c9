#pragma once
/// @file
/// MoveIt's Semantic Robot Description Format (SRDF), read with tinyxml2 and checked against the robot's URDF:
/// planning groups (chains, joints, links, subgroups), group states, end effectors, passive joints and disabled
/// collision pairs. What a planning group means for planning is PlanningGroup.h.

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "pathlab/core/RobotModel.h"

namespace pathlab::core
{

/// SRDF files larger than this are refused before parsing (the Panda's is 9 kB).
inline constexpr std::size_t kMaxSrdfBytes = 8u * 1024u * 1024u;

/// A `<group>`: what it lists, as written (each name checked against the URDF).
struct SrdfGroup
{
    std::string name;
    std::vector<std::pair<std::string, std::string>> chains;  ///< (base_link, tip_link)
    std::vector<std::string> joints;
    std::vector<std::string> links;
    std::vector<std::string> subgroups;
    int line = 0;
};

/// A `<group_state>`: joint values (rad or m) of a group, by joint name.
struct SrdfGroupState
{
    std::string name;
    std::string group;
    std::vector<std::pair<std::string, double>> values;
    int line = 0;
};

/// An `<end_effector>`.
struct SrdfEndEffector
{
    std::string name;
    std::string group;
    std::string parentLink;
    std::string parentGroup;  ///< may be empty
};

/// A `<disable_collisions>` pair and its reason ("Adjacent", "Never", "Default", ...).
struct SrdfDisabledPair
{
    std::string link1;
    std::string link2;
    std::string reason;
};

/// A whole SRDF. Virtual joints are read and ignored (PathLab's robots have a fixed base: the scene's frame).
struct SrdfModel
{
    std::string sourceName;
    std::string robotName;
    std::vector<SrdfGroup> groups;
    std::vector<SrdfGroupState> groupStates;
    std::vector<SrdfEndEffector> endEffectors;
    std::vector<std::string> passiveJoints;
    std::vector<SrdfDisabledPair> disabledPairs;

    /// The group called @p name, or nullptr.
    const SrdfGroup *group(const std::string &name) const;
    /// The state @p name of group @p group, or nullptr.
    const SrdfGroupState *groupState(const std::string &group, const std::string &name) const;
};

/// Reads an SRDF file and checks every joint, link and group it names against @p robot (the full URDF model).
/// @throws Error naming the file, the line and the element: unreadable or malformed XML, an unknown joint, link
///         or group, a chain whose base is not above its tip, a subgroup cycle, a value that is not a number.
SrdfModel loadSrdfFile(const std::filesystem::path &file, const RobotModel &robot);

/// loadSrdfFile() for SRDF text; @p sourceName names it in messages.
SrdfModel parseSrdf(const std::string &xml, const std::string &sourceName, const RobotModel &robot);

/// Every URDF joint name of group @p group: its chains' joints (from the base's child down to the tip), its
/// joints, the parent joints of its links, and its subgroups', without repeats, in the robot's link order.
/// Fixed, mimic and passive joints are included (PlanningGroup picks the variables).
/// @throws Error for an unknown group.
std::vector<std::string> groupJointNames(const SrdfModel &srdf, const RobotModel &robot, const std::string &group);

/// Every link of group @p group (chains' links, listed links, child links of listed joints, subgroups').
std::vector<std::string> groupLinkNames(const SrdfModel &srdf, const RobotModel &robot, const std::string &group);

}  // namespace pathlab::core
