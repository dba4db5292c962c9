#include "pathlab/render/Camera.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "pathlab/render/Scene.h"

namespace pathlab::render
{

namespace
{

constexpr double kPi = 3.14159265358979323846;
constexpr double degToRad(double deg)
{
    return deg * kPi / 180.0;
}

// True isometric elevation: the view direction makes equal angles with the three axes.
const double kIsoPitchDeg = std::atan(1.0 / std::sqrt(2.0)) * 180.0 / kPi;

struct Basis
{
    Eigen::Vector3d right, up, back;  // back points from the target towards the eye
};

Basis basisOf(const Camera &camera)
{
    Basis b;
    b.back = (camera.eye - camera.target).normalized();
    b.right = camera.up.cross(b.back);
    if (b.right.squaredNorm() < 1e-24)  // up parallel to the view direction: pick any perpendicular
        b.right = b.back.unitOrthogonal();
    b.right.normalize();
    b.up = b.back.cross(b.right);
    return b;
}

void extendByBox(Bounds &bounds, const Eigen::Isometry3d &pose, const Eigen::Vector3d &halfExtent)
{
    for (int corner = 0; corner < 8; ++corner)
    {
        const Eigen::Vector3d local((corner & 1) != 0 ? halfExtent.x() : -halfExtent.x(),
                                    (corner & 2) != 0 ? halfExtent.y() : -halfExtent.y(),
                                    (corner & 4) != 0 ? halfExtent.z() : -halfExtent.z());
        bounds.extend(pose * local);
    }
}

}  // namespace

Bounds sceneBounds(const Scene &scene, bool includeGrid)
{
    Bounds bounds;
    for (const Primitive &p : scene.primitives)
    {
        switch (p.shape)
        {
            case Shape::Box:
                extendByBox(bounds, p.pose, 0.5 * p.size);
                break;
            case Shape::Sphere:
                bounds.extend(p.pose.translation() - Eigen::Vector3d::Constant(p.radius));
                bounds.extend(p.pose.translation() + Eigen::Vector3d::Constant(p.radius));
                break;
            case Shape::Cylinder:
                extendByBox(bounds, p.pose, Eigen::Vector3d(p.radius, p.radius, 0.5 * p.length));
                break;
            case Shape::Mesh:
                if (p.mesh && !p.mesh->bounds.isEmpty())
                {
                    Eigen::Isometry3d centred = p.pose;
                    centred.translate(p.mesh->bounds.center());
                    extendByBox(bounds, centred, 0.5 * p.mesh->bounds.sizes());
                }
                break;
        }
    }
    for (const Polyline &line : scene.polylines)
        for (const Eigen::Vector3d &point : line.points)
            bounds.extend(point);
    for (const PointSet &set : scene.pointSets)
        for (const Eigen::Vector3d &point : set.points)
            bounds.extend(point);
    for (const LineSet &set : scene.lineSets)
        for (const Eigen::Vector3d &point : set.vertices)
            bounds.extend(point);
    if (scene.axes.visible)
    {
        bounds.extend(scene.axes.pose.translation());
        for (int axis = 0; axis < 3; ++axis)
            bounds.extend(scene.axes.pose * (scene.axes.length * Eigen::Vector3d::Unit(axis)));
    }
    if (includeGrid && scene.grid.visible)
    {
        const Eigen::Vector3d half(0.5 * scene.grid.size, 0.5 * scene.grid.size, 0.0);
        bounds.extend(scene.grid.center - half);
        bounds.extend(scene.grid.center + half);
    }
    return bounds;
}

std::optional<CameraPreset> cameraPresetFromString(std::string_view name)
{
    for (CameraPreset preset : {CameraPreset::Iso, CameraPreset::Top, CameraPreset::Front, CameraPreset::Side})
        if (name == toString(preset))
            return preset;
    return std::nullopt;
}

std::string_view toString(CameraPreset preset)
{
    switch (preset)
    {
        case CameraPreset::Iso:
            return "iso";
        case CameraPreset::Top:
            return "top";
        case CameraPreset::Front:
            return "front";
        case CameraPreset::Side:
            return "side";
    }
    return "iso";
}

Camera Camera::orbit(const Eigen::Vector3d &target, double yawDeg, double pitchDeg, double distance, double fovYDeg)
{
    const double yaw = degToRad(yawDeg);
    const double pitch = degToRad(pitchDeg);
    Camera camera;
    camera.target = target;
    camera.eye = target + distance * Eigen::Vector3d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                                     std::sin(pitch));
    camera.up = Eigen::Vector3d(-std::sin(pitch) * std::cos(yaw), -std::sin(pitch) * std::sin(yaw), std::cos(pitch));
    camera.fovYDeg = fovYDeg;
    camera.nearClip = std::max(distance * 0.01, 1e-4);
    camera.farClip = std::max(distance * 10.0, 1.0);
    return camera;
}

Camera Camera::preset(CameraPreset preset, const Bounds &bounds, double aspect, double margin)
{
    double yaw = -45.0;
    double pitch = kIsoPitchDeg;
    switch (preset)
    {
        case CameraPreset::Iso:
            break;
        case CameraPreset::Top:
            yaw = -90.0;
            pitch = 90.0;
            break;
        case CameraPreset::Front:
            yaw = -90.0;
            pitch = 0.0;
            break;
        case CameraPreset::Side:
            yaw = 0.0;
            pitch = 0.0;
            break;
    }
    Camera camera = orbit(bounds.isEmpty() ? Eigen::Vector3d::Zero() : bounds.center(), yaw, pitch, 2.0);
    camera.fitToBounds(bounds, aspect, margin);
    return camera;
}

void Camera::fitToBounds(const Bounds &bounds, double aspect, double margin)
{
    if (bounds.isEmpty())
        return;
    const Basis basis = basisOf(*this);
    const Eigen::Vector3d center = bounds.center();
    // A single point (or a flat line) still gets a sensible frame: pad degenerate boxes to 1 unit.
    Eigen::Vector3d half = 0.5 * (bounds.max - bounds.min);
    if (half.norm() < 1e-9)
        half = Eigen::Vector3d::Constant(0.5);
    const double radius = half.norm();

    std::array<Eigen::Vector3d, 8> corners;
    for (int c = 0; c < 8; ++c)
        corners[static_cast<std::size_t>(c)] =
            Eigen::Vector3d((c & 1) != 0 ? half.x() : -half.x(), (c & 2) != 0 ? half.y() : -half.y(),
                            (c & 4) != 0 ? half.z() : -half.z());
    margin = std::max(margin, 1e-3);
    aspect = std::max(aspect, 1e-6);
    target = center;

    if (projection == Projection::Orthographic)
    {
        double height = 0.0;
        for (const Eigen::Vector3d &rel : corners)
            height =
                std::max({height, 2.0 * std::abs(rel.dot(basis.up)), 2.0 * std::abs(rel.dot(basis.right)) / aspect});
        orthoHeight = height * margin;
        const double distance = 3.0 * radius;
        eye = center + distance * basis.back;
        nearClip = distance * 0.01;
        farClip = distance + 10.0 * radius;
        return;
    }

    // Perspective: the eye distance at which every corner is inside the frustum. A corner at (x, y) in the
    // image plane and z towards the eye needs tan(half fov) * (d - z) >= |x| (or |y|).
    const double tanY = std::tan(0.5 * degToRad(fovYDeg)) / margin;
    const double tanX = tanY * aspect;
    double distance = 0.0;
    for (const Eigen::Vector3d &rel : corners)
    {
        const double z = rel.dot(basis.back);
        distance =
            std::max({distance, z + std::abs(rel.dot(basis.right)) / tanX, z + std::abs(rel.dot(basis.up)) / tanY});
    }
    eye = center + distance * basis.back;
    // Near just in front of the nearest corner; far well beyond the box so a floor grid larger than the
    // scene is not cut off.
    farClip = 3.0 * (distance + radius);
    nearClip = std::max(0.5 * (distance - radius), farClip * 1e-4);
}

Eigen::Matrix4d Camera::viewMatrix() const
{
    const Basis b = basisOf(*this);
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    view.block<1, 3>(0, 0) = b.right.transpose();
    view.block<1, 3>(1, 0) = b.up.transpose();
    view.block<1, 3>(2, 0) = b.back.transpose();
    view(0, 3) = -b.right.dot(eye);
    view(1, 3) = -b.up.dot(eye);
    view(2, 3) = -b.back.dot(eye);
    return view;
}

Eigen::Matrix4d Camera::projectionMatrix(double aspect) const
{
    const double n = nearClip;
    const double f = farClip;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    if (projection == Projection::Orthographic)
    {
        const double h = orthoHeight;
        const double w = orthoHeight * aspect;
        m(0, 0) = 2.0 / w;
        m(1, 1) = 2.0 / h;
        m(2, 2) = -2.0 / (f - n);
        m(2, 3) = -(f + n) / (f - n);
        m(3, 3) = 1.0;
        return m;
    }
    const double t = 1.0 / std::tan(0.5 * degToRad(fovYDeg));
    m(0, 0) = t / aspect;
    m(1, 1) = t;
    m(2, 2) = (f + n) / (n - f);
    m(2, 3) = 2.0 * f * n / (n - f);
    m(3, 2) = -1.0;
    return m;
}

Eigen::Matrix4d Camera::viewProjectionMatrix(int width, int height) const
{
    const double aspect = static_cast<double>(std::max(width, 1)) / static_cast<double>(std::max(height, 1));
    return projectionMatrix(aspect) * viewMatrix();
}

std::optional<Eigen::Vector3d> Camera::project(const Eigen::Vector3d &world, int width, int height) const
{
    const Eigen::Vector4d clip = viewProjectionMatrix(width, height) * world.homogeneous();
    if (clip.w() <= 1e-12)
        return std::nullopt;
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return Eigen::Vector3d((ndc.x() * 0.5 + 0.5) * width, (0.5 - ndc.y() * 0.5) * height, ndc.z() * 0.5 + 0.5);
}

}  // namespace pathlab::render
