#include "pathlab/core/SceneGeometry.h"

#include "pathlab/core/Error.h"
#include "pathlab/core/Mesh.h"
#include "pathlab/core/SceneIO.h"

#include <cmath>

#include <Eigen/Geometry>

namespace pathlab::core
{

Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d &rpy)
{
    return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d &r)
{
    // atan2 forms rather than asin: accurate near pitch = ±90°.
    const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
    if (std::hypot(r(2, 1), r(2, 2)) < 1e-12)
        return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};  // gimbal lock: put all of the turn in yaw
    return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Matrix3d ToolOrientation::rotation() const
{
    if (quaternion)
        return Eigen::Quaterniond((*quaternion)[3], (*quaternion)[0], (*quaternion)[1], (*quaternion)[2])
            .normalized()
            .toRotationMatrix();
    return rpy ? rpyToRotation(*rpy) : Eigen::Matrix3d::Identity();
}

Eigen::Isometry3d obstaclePose(const SceneObstacle &obstacle)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = obstacle.position;
    pose.linear() = rpyToRotation(obstacle.rpy);
    return pose;
}

WallBox wallBox(const WallShape &wall, double planarHeight)
{
    const Eigen::Vector2d d = wall.to - wall.from;
    const Eigen::Vector2d centre = 0.5 * (wall.from + wall.to);
    WallBox box;
    const bool planar = wall.height == 0.0;
    box.size = {d.norm() + wall.thickness, wall.thickness, planar ? planarHeight : wall.height};
    box.pose.translation() = Eigen::Vector3d(centre.x(), centre.y(), planar ? 0.0 : 0.5 * wall.height);
    box.pose.linear() = Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return box;
}

Shape meshShape(const Scene &scene, const SceneObstacle &obstacle, const MeshShape &mesh)
{
    Shape shape;
    shape.type = ShapeType::Mesh;
    shape.meshUri = mesh.file;
    const std::string what = "obstacle '" + obstacle.name + "' mesh";
    try
    {
        if (mesh.file.empty())
        {
            std::vector<Eigen::Vector3d> vertices;
            for (const Eigen::Vector3d &v : mesh.vertices)
                vertices.push_back(v.cwiseProduct(mesh.scale));
            shape.mesh = meshFromTriangles(vertices, mesh.triangles, what);
        }
        else
            shape.mesh = loadMesh(mesh.path, mesh.scale, what);
        if (mesh.convexHull)
        {
            shape.mesh = convexHull(*shape.mesh, what);
            shape.convexHull = true;
        }
    }
    catch (const Error &e)
    {
        throw Error(sceneLocation(scene, obstacle.mark, "obstacle '" + obstacle.name + "'", e.what()));
    }
    return shape;
}

std::vector<Obstacle> collisionObstacles(const Scene &scene)
{
    std::vector<Obstacle> out;
    out.reserve(scene.obstacles.size());
    for (const SceneObstacle &o : scene.obstacles)
    {
        Obstacle c;
        c.name = o.name;
        c.pose = obstaclePose(o);
        if (const auto *b = std::get_if<BoxShape>(&o.geometry))
        {
            c.shape.type = ShapeType::Box;
            c.shape.size = b->size;
        }
        else if (const auto *s = std::get_if<SphereShape>(&o.geometry))
        {
            c.shape.type = ShapeType::Sphere;
            c.shape.radius = s->radius;
        }
        else if (const auto *cy = std::get_if<CylinderShape>(&o.geometry))
        {
            c.shape.type = ShapeType::Cylinder;
            c.shape.radius = cy->radius;
            c.shape.length = cy->length;
        }
        else if (const auto *cone = std::get_if<ConeShape>(&o.geometry))
        {
            c.shape.type = ShapeType::Cone;
            c.shape.radius = cone->radius;
            c.shape.length = cone->length;
        }
        else if (const auto *m = std::get_if<MeshShape>(&o.geometry))
            c.shape = meshShape(scene, o, *m);
        else
        {
            const WallBox w = wallBox(std::get<WallShape>(o.geometry));
            c.shape.type = ShapeType::Box;
            c.shape.size = w.size;
            c.pose = c.pose * w.pose;
        }
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace pathlab::core
