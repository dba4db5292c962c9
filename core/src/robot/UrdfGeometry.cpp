#include "UrdfGeometry.h"

#include "UrdfText.h"
#include "pathlab/core/Error.h"

namespace pathlab::core::detail
{

LinkGeometry toGeometry(const urdf::GeometrySharedPtr &geometry, const urdf::Pose &origin,
                        const GeometryContext &context)
{
    const std::string &source = context.source;
    const std::string &field = context.field;
    if (!geometry)
        throw Error(formatLocation(source, 0, 0, field, "has no geometry"));
    LinkGeometry out;
    out.origin = toIsometry(origin);
    if (!isFinite(out.origin))
        throw Error(formatLocation(source, 0, 0, field + " origin", "not a finite pose"));
    switch (geometry->type)
    {
        case urdf::Geometry::BOX:
        {
            const auto &box = static_cast<const urdf::Box &>(*geometry);
            out.shape.type = ShapeType::Box;
            out.shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
            if (!(out.shape.size.minCoeff() > 0.0))
                throw Error(formatLocation(source, 0, 0, field + " box", "sizes must be positive"));
            break;
        }
        case urdf::Geometry::SPHERE:
            out.shape.type = ShapeType::Sphere;
            out.shape.radius = static_cast<const urdf::Sphere &>(*geometry).radius;
            if (!(out.shape.radius > 0.0))
                throw Error(formatLocation(source, 0, 0, field + " sphere", "radius must be positive"));
            break;
        case urdf::Geometry::CYLINDER:
        {
            const auto &cylinder = static_cast<const urdf::Cylinder &>(*geometry);
            out.shape.type = ShapeType::Cylinder;
            out.shape.radius = cylinder.radius;
            out.shape.length = cylinder.length;
            if (!(out.shape.radius > 0.0) || !(out.shape.length > 0.0))
                throw Error(formatLocation(source, 0, 0, field + " cylinder", "radius and length must be positive"));
            break;
        }
        case urdf::Geometry::MESH:
        {
            const auto &mesh = static_cast<const urdf::Mesh &>(*geometry);
            const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
            const std::filesystem::path file =
                context.options->packages.resolve(mesh.filename, source, field + " mesh");
            out.shape.type = ShapeType::Mesh;
            out.shape.meshUri = mesh.filename;
            // The mesh's own errors name its file; this names the URDF and the link too.
            try
            {
                const std::string what = "mesh '" + mesh.filename + "'";
                out.shape.mesh = loadMesh(file, scale, what);
                if (context.collision && context.options->convexHull)
                {
                    out.shape.mesh = convexHull(*out.shape.mesh, what);
                    out.shape.convexHull = true;
                }
            }
            catch (const Error &e)
            {
                throw Error(formatLocation(source, 0, 0, field, e.what()));
            }
            break;
        }
        default:
            throw Error(formatLocation(source, 0, 0, field, "unknown geometry type"));
    }
    return out;
}

}  // namespace pathlab::core::detail
