#pragma once
/// @file
/// The picture of a planning problem: obstacles, the robot, start and goal ghosts, tool paths, the Bézier
/// control polygon, expanded nodes, as a pathlab::render::Scene.

#include <optional>
#include <string>
#include <vector>

#include "pathlab/core/Problem.h"
#include "pathlab/render/Camera.h"
#include "pathlab/render/Scene.h"

namespace pathlab::view
{

/// A joint path to draw, as the tool point's trace.
struct PathView
{
    std::string label;                           ///< legend text (planner name)
    std::vector<std::vector<double>> jointPath;  ///< configurations (rad; point robots m)
    std::optional<render::Rgba> color;           ///< default: the planner's palette colour
};

/// Which of a robot's geometries a picture shows.
enum class RobotGeometry
{
    Visual,    ///< URDF `<visual>` elements (meshes with their normals and colours); links without any: collision
    Collision  ///< URDF `<collision>` elements: what the collision checker sees
};

/// What to put in the picture.
struct ViewOptions
{
    RobotGeometry robotGeometry = RobotGeometry::Visual;
    bool robotAtStart = true;                    ///< the arm drawn solid at the start configuration
    std::optional<std::vector<double>> robotAt;  ///< or at this configuration (animation, scrubbing)
    bool ghosts = true;                          ///< translucent start and goal poses
    bool controlPolygon = true;                  ///< the scene's Bézier control points
    bool grid = true;
    bool axes = true;
    std::vector<std::string> highlightObstacles;  ///< drawn highlighted (e.g. colliding)
    std::vector<std::string> highlightLinks;      ///< robot links drawn highlighted at the shown pose
    std::vector<Eigen::Vector3d> nodes;           ///< e.g. A*'s expanded nodes (tool points, m)
    /// A planner's graph drawn through the tool points of its vertices (a tree, a roadmap, a lattice).
    std::vector<std::vector<double>> graphVertices;
    std::vector<std::pair<unsigned int, unsigned int>> graphEdges;
    std::string graphLabel = "planner graph";
    std::string caption;  ///< default: the scene name
};

/// The colour every picture, plot and GUI view gives planner @p label (pathlab::charts palette).
render::Rgba plannerColor(const std::string &label);

/// Builds the render scene. Planar scenes are drawn flat at z = 0 (obstacles as thin slabs).
render::Scene makeRenderScene(const core::PlanningProblem &problem, const std::vector<PathView> &paths,
                              const ViewOptions &options = {});

/// The tool trace of a joint path, densified at the problem's motion resolution so joint-space straight
/// segments show their true curved tool path.
std::vector<Eigen::Vector3d> toolTrace(const core::PlanningProblem &problem,
                                       const std::vector<std::vector<double>> &jointPath);

/// The camera for a named view ("iso", "top", "front", "side"); planar scenes default to "top".
/// @throws core::Error for an unknown name.
render::Camera cameraFor(const core::PlanningProblem &problem, const render::Scene &scene, const std::string &view,
                         double aspect);

}  // namespace pathlab::view
