#include "FclObjects.h"

#include <map>
#include <tuple>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include "pathlab/core/Error.h"

namespace pathlab::core::detail
{

namespace
{

/// A mesh's triangles over welded vertices (parts joined, equal positions merged), in double precision.
struct WeldedMesh
{
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;
};

WeldedMesh weld(const TriangleMesh &mesh)
{
    WeldedMesh out;
    std::map<std::tuple<float, float, float>, int> indexOf;
    for (const MeshPart &part : mesh.parts)
    {
        std::vector<int> map(part.positions.size());
        for (std::size_t v = 0; v < part.positions.size(); ++v)
        {
            const Eigen::Vector3f &p = part.positions[v];
            const auto [it, inserted] =
                indexOf.emplace(std::make_tuple(p.x(), p.y(), p.z()), static_cast<int>(out.vertices.size()));
            if (inserted)
                out.vertices.push_back(p.cast<double>());
            map[v] = it->second;
        }
        for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3)
            out.triangles.push_back({map[part.indices[t]], map[part.indices[t + 1]], map[part.indices[t + 2]]});
    }
    return out;
}

/// Moves every vertex out by @p padding along the area-weighted normal of the faces around it.
void pad(WeldedMesh &mesh, double padding)
{
    if (padding <= 0.0)
        return;
    std::vector<Eigen::Vector3d> normals(mesh.vertices.size(), Eigen::Vector3d::Zero());
    for (const auto &t : mesh.triangles)
    {
        const Eigen::Vector3d n =
            (mesh.vertices[static_cast<std::size_t>(t[1])] - mesh.vertices[static_cast<std::size_t>(t[0])])
                .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - mesh.vertices[static_cast<std::size_t>(t[0])]);
        for (int i : t)
            normals[static_cast<std::size_t>(i)] += n;
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        if (normals[v].norm() > 0.0)
            mesh.vertices[v] += padding * normals[v].normalized();
}

std::shared_ptr<fcl::CollisionGeometryd> convexOf(const std::vector<Eigen::Vector3d> &vertices,
                                                  const std::vector<std::vector<int>> &faces)
{
    auto points = std::make_shared<std::vector<Eigen::Vector3d>>(vertices);
    auto list = std::make_shared<std::vector<int>>();
    for (const auto &face : faces)
    {
        list->push_back(static_cast<int>(face.size()));
        list->insert(list->end(), face.begin(), face.end());
    }
    return std::make_shared<fcl::Convexd>(points, static_cast<int>(faces.size()), list);
}

/// The box [min, max] as a convex polytope in the mesh's own frame (so it keeps the element's origin).
std::shared_ptr<fcl::CollisionGeometryd> boxPolytope(const Eigen::Vector3d &min, const Eigen::Vector3d &max)
{
    std::vector<Eigen::Vector3d> corners;
    for (int i = 0; i < 8; ++i)
        corners.emplace_back(i & 1 ? max.x() : min.x(), i & 2 ? max.y() : min.y(), i & 4 ? max.z() : min.z());
    // Outward, counter-clockwise seen from outside.
    const std::vector<std::vector<int>> faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    return convexOf(corners, faces);
}

std::shared_ptr<fcl::CollisionGeometryd> meshGeometry(const Shape &shape, double padding, double growth)
{
    if (!shape.mesh)
        throw Error("collision: a mesh shape without triangles");
    if (growth > 0.0)
    {
        const Eigen::Vector3d reach = Eigen::Vector3d::Constant(padding + growth);
        return boxPolytope(shape.mesh->bounds.min() - reach, shape.mesh->bounds.max() + reach);
    }
    WeldedMesh welded = weld(*shape.mesh);
    pad(welded, padding);
    if (shape.convexHull)
    {
        std::vector<std::vector<int>> faces;
        faces.reserve(welded.triangles.size());
        for (const auto &t : welded.triangles)
            faces.push_back({t[0], t[1], t[2]});
        return convexOf(welded.vertices, faces);
    }
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(welded.triangles.size());
    for (const auto &t : welded.triangles)
        triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                               static_cast<std::size_t>(t[2]));
    model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(welded.vertices.size()));
    model->addSubModel(welded.vertices, triangles);
    model->endModel();
    return model;
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> makeFclGeometry(const Shape &shape, double padding, double growth)
{
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    const double grow = padding + growth;
    switch (shape.type)
    {
        case ShapeType::Box:
            geometry = std::make_shared<fcl::Boxd>(shape.size.x() + 2 * grow, shape.size.y() + 2 * grow,
                                                   shape.size.z() + 2 * grow);
            break;
        case ShapeType::Sphere:
            geometry = std::make_shared<fcl::Sphered>(shape.radius + grow);
            break;
        case ShapeType::Cylinder:
            geometry = std::make_shared<fcl::Cylinderd>(shape.radius + grow, shape.length + 2 * grow);
            break;
        case ShapeType::Cone:
            // Radius and length grown by the padding: contains the cone grown by it only up to the tip's
            // sharpness, as MoveIt pads cones.
            geometry = std::make_shared<fcl::Coned>(shape.radius + grow, shape.length + 2 * grow);
            break;
        case ShapeType::Mesh:
            geometry = meshGeometry(shape, padding, growth);
            break;
    }
    geometry->computeLocalAABB();
    return geometry;
}

}  // namespace pathlab::core::detail
