// Convex hulls of meshes through Qhull's reentrant C API (libqhull_r): what a `convex_hull: true` robot or
// obstacle collides with.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

extern "C"
{
#include <libqhull_r/qhull_ra.h>
}

#include "pathlab/core/Error.h"
#include "pathlab/core/Mesh.h"

namespace pathlab::core
{

namespace
{

/// Qhull's state and its error stream (Qhull writes its messages to a FILE; they are kept for the Error).
class QhullRun
{
public:
    QhullRun()
    {
        errors_ = open_memstream(&text_, &size_);
        qh_zero(&qh_, errors_);
    }
    ~QhullRun()
    {
        int curlong = 0;
        int totlong = 0;
        qh_freeqhull(&qh_, !qh_ALL);
        qh_memfreeshort(&qh_, &curlong, &totlong);
        if (errors_)
            std::fclose(errors_);
        std::free(text_);
    }
    QhullRun(const QhullRun &) = delete;
    QhullRun &operator=(const QhullRun &) = delete;

    qhT *get()
    {
        return &qh_;
    }
    FILE *errors() const
    {
        return errors_;
    }
    /// Qhull's first message line ("QH6154 qhull precision error: initial simplex is flat ...").
    std::string message()
    {
        if (errors_)
            std::fflush(errors_);
        std::string s = text_ ? std::string(text_, size_) : std::string();
        const auto end = s.find('\n');
        return end == std::string::npos ? s : s.substr(0, end);
    }

private:
    qhT qh_{};
    FILE *errors_ = nullptr;
    char *text_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace

std::shared_ptr<const TriangleMesh> convexHull(const TriangleMesh &mesh, const std::string &what)
{
    const std::string source = mesh.path.empty() ? std::string() : mesh.path.string();
    auto fail = [&](const std::string &why)
    {
        throw Error(formatLocation(source, 0, 0, what, why));
    };
    std::vector<coordT> points;
    points.reserve(3 * mesh.vertexCount());
    for (const MeshPart &part : mesh.parts)
        for (const Eigen::Vector3f &p : part.positions)
            points.insert(points.end(), {p.x(), p.y(), p.z()});
    if (points.size() < 12)
        fail("a convex hull needs at least 4 vertices, the mesh has " + std::to_string(points.size() / 3));
    // Qhull divides by coordinate spans and squares them: a non-finite or astronomically large vertex crashes it
    // (qh_normalize2; found by fuzz_mesh), so such meshes are refused before it sees them.
    constexpr double kLargestCoordinate = 1e9;  // m: far beyond any robot or scene, far below overflow when squared
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!std::isfinite(points[i]) || std::abs(points[i]) > kLargestCoordinate)
            fail("vertex " + std::to_string(i / 3) + " has a coordinate that is not a finite number within 1e9 m");

    QhullRun run;
    char options[] = "qhull Qt";  // triangulated output
    const int exitCode = qh_new_qhull(run.get(), 3, static_cast<int>(points.size() / 3), points.data(), False, options,
                                      nullptr, run.errors());
    if (exitCode != 0)
        fail("cannot compute the convex hull (the mesh may be flat): " + run.message());

    qhT *qh = run.get();
    std::vector<Eigen::Vector3d> vertices;
    std::vector<int> indexOf(points.size() / 3, -1);
    std::vector<std::array<std::uint32_t, 3>> triangles;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    vertexT *vertex = nullptr;
    vertexT **vertexp = nullptr;
    FORALLvertices
    {
        const int id = qh_pointid(qh, vertex->point);
        indexOf[static_cast<std::size_t>(id)] = static_cast<int>(vertices.size());
        vertices.emplace_back(vertex->point[0], vertex->point[1], vertex->point[2]);
        centre += vertices.back();
    }
    centre /= static_cast<double>(vertices.size());
    facetT *facet = nullptr;
    FORALLfacets
    {
        std::array<std::uint32_t, 3> t{};
        int k = 0;
        FOREACHvertex_(facet->vertices)
        {
            if (k < 3)
                t[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(indexOf[qh_pointid(qh, vertex->point)]);
            ++k;
        }
        if (k != 3)
            continue;
        // Outward: the face normal points away from the hull's interior (its vertices' centroid is inside).
        const Eigen::Vector3d &a = vertices[t[0]];
        const Eigen::Vector3d n = (vertices[t[1]] - a).cross(vertices[t[2]] - a);
        if (n.dot(a - centre) < 0.0)
            std::swap(t[1], t[2]);
        triangles.push_back(t);
    }
    // Shared vertices (FCL's Convex wants each once), normals the normalised sum of the faces around a vertex.
    auto hull = std::make_shared<TriangleMesh>();
    hull->path = mesh.path;
    hull->scale = mesh.scale;
    MeshPart part;
    for (const Eigen::Vector3d &v : vertices)
        part.positions.push_back(v.cast<float>());
    part.normals.assign(vertices.size(), Eigen::Vector3f::Zero());
    for (const auto &t : triangles)
    {
        const Eigen::Vector3d n = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
        for (std::uint32_t i : t)
        {
            part.indices.push_back(i);
            part.normals[i] += n.cast<float>();
        }
    }
    for (Eigen::Vector3f &n : part.normals)
        if (n.norm() > 0.0f)
            n.normalize();
    hull->parts.push_back(std::move(part));
    hull->bounds.setEmpty();
    for (const Eigen::Vector3d &v : vertices)
        hull->bounds.extend(v);
    return hull;
}

}  // namespace pathlab::core
