#pragma once
// The URDF text before and around urdfdom: the checks that give a line and column (numbers, limits, nesting, size)
// and urdfdom's parse with its console messages turned into one Error. Private to core/src/robot/.

#include <map>
#include <string>

#include <Eigen/Geometry>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_world/types.h>

namespace pathlab::core::detail
{

/// What the text scan learns that urdfdom does not keep.
struct XmlFacts
{
    std::map<std::string, int> jointOrder;       ///< joint name -> position in the file
    std::map<std::string, double> acceleration;  ///< joint name -> pathlab:acceleration
};

/// Checks the URDF core of @p robot (numbers, limits) with locations, and fills @p facts.
void scanUrdf(const TiXmlElement *robot, const std::string &source, XmlFacts &facts);

/// Refuses text TinyXML must not see: too large, or nested deeper than kMaxUrdfNesting.
void checkUrdfText(const std::string &xml, const std::string &source);

/// urdfdom's parse, its console messages collected into the Error it throws.
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string &xml, const std::string &source);

Eigen::Isometry3d toIsometry(const urdf::Pose &pose);
bool isFinite(const Eigen::Isometry3d &t);

}  // namespace pathlab::core::detail
