#pragma once
/// @file
/// Camera, presets (iso, top, front, side), fitting to scene bounds, and the matrices the renderer uses, so
/// that callers and tests can project world points to pixels exactly as the image shows them.
///
/// World frame z up. Front looks along +y (x to the right), side looks along -x (y to the right), top looks
/// down -z (x right, y up), iso looks from +x, -y, +z.

#include <limits>
#include <optional>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pathlab::render
{

struct Scene;

/// An axis-aligned box; empty until extended.
struct Bounds
{
    Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

    bool isEmpty() const
    {
        return (min.array() > max.array()).any();
    }
    void extend(const Eigen::Vector3d &point)
    {
        min = min.cwiseMin(point);
        max = max.cwiseMax(point);
    }
    void extend(const Bounds &other)
    {
        if (!other.isEmpty())
        {
            extend(other.min);
            extend(other.max);
        }
    }
    Eigen::Vector3d center() const
    {
        return 0.5 * (min + max);
    }
    /// Half the diagonal (0 for an empty box).
    double radius() const
    {
        return isEmpty() ? 0.0 : 0.5 * (max - min).norm();
    }
};

/// Bounds of everything drawn in the scene's world: primitives (exactly, through their poses), polylines,
/// point sets, line sets, and the axes if visible. The grid only when @p includeGrid, since a large grid
/// would otherwise shrink what matters.
Bounds sceneBounds(const Scene &scene, bool includeGrid = false);

/// Named viewpoints.
enum class CameraPreset
{
    Iso,
    Top,
    Front,
    Side
};

/// "iso", "top", "front", "side" (what `--view` accepts); nullopt for anything else.
std::optional<CameraPreset> cameraPresetFromString(std::string_view name);
/// The name cameraPresetFromString() accepts.
std::string_view toString(CameraPreset preset);

/// Perspective or parallel projection.
enum class Projection
{
    Perspective,
    Orthographic
};

/// A look-at camera. Aspect ratio comes from the image at render time.
struct Camera
{
    Eigen::Vector3d eye = Eigen::Vector3d(1.2, -1.2, 1.0);
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< need not be orthogonal to the view direction
    Projection projection = Projection::Perspective;
    double fovYDeg = 35.0;     ///< perspective: vertical field of view
    double orthoHeight = 1.0;  ///< orthographic: visible height in world units
    double nearClip = 0.01;
    double farClip = 100.0;

    /// Camera on a sphere around @p target: @p yawDeg about +z from +x, @p pitchDeg above the x-y plane
    /// (90 looks straight down, with +y up in the image when yaw is -90). The up vector is the direction
    /// of increasing pitch, so it is never parallel to the view direction.
    static Camera orbit(const Eigen::Vector3d &target, double yawDeg, double pitchDeg, double distance,
                        double fovYDeg = 35.0);

    /// A preset viewpoint fitted to @p bounds for an image of aspect @p aspect (width / height).
    /// Perspective; top, front and side look straight along an axis.
    static Camera preset(CameraPreset preset, const Bounds &bounds, double aspect, double margin = 1.08);

    /// Keeps the view direction and up vector; moves the target to the bounds' centre and the eye (or sets
    /// orthoHeight) so that the whole box is in view with @p margin (1 = touching the image border), and sets
    /// near/far planes around it. Leaves the camera unchanged for empty bounds.
    void fitToBounds(const Bounds &bounds, double aspect, double margin = 1.08);

    /// World to camera (OpenGL convention: camera looks down -z).
    Eigen::Matrix4d viewMatrix() const;
    /// Camera to clip space for @p aspect (width / height); depth maps to [-1, 1].
    Eigen::Matrix4d projectionMatrix(double aspect) const;
    /// projectionMatrix(width / height) * viewMatrix().
    Eigen::Matrix4d viewProjectionMatrix(int width, int height) const;

    /// Where @p world lands in a width x height image: x right and y down from the top-left corner in pixels
    /// (pixel (i, j) covers [i, i+1) x [j, j+1)), z the window depth in [0, 1]. nullopt when the point is
    /// behind the camera.
    std::optional<Eigen::Vector3d> project(const Eigen::Vector3d &world, int width, int height) const;
};

}  // namespace pathlab::render
