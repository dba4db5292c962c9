#pragma once
/// @file
/// Triangle meshes read from STL (ASCII and binary), OBJ and Collada (DAE) files through assimp, for robot link
/// geometry and scene obstacles: positions, per-vertex normals and per-part colours (what a renderer draws), and
/// the convex hull (Qhull) where a collision check may trade concavities for speed.
///
/// Every file is read once per process: loadMesh() keeps what it read, keyed by the resolved path, the scale and
/// the file's size and modification time (an edited file is read again).

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace pathlab::core
{

/// Mesh files larger than this are refused before they are parsed (the Panda's largest visual mesh is 1.7 MB).
inline constexpr std::uintmax_t kMaxMeshFileBytes = 256u * 1024u * 1024u;
/// Meshes with more triangles than this are refused (a binary STL's header is checked before anything is read).
inline constexpr std::uint64_t kMaxMeshTriangles = 5'000'000;

/// One part of a mesh with one material: triangles over vertices that each carry a unit normal. Positions are in
/// the mesh's own frame, in metres, with the scale applied.
struct MeshPart
{
    std::vector<Eigen::Vector3f> positions;
    std::vector<Eigen::Vector3f> normals;  ///< one per position, unit length
    std::vector<std::uint32_t> indices;    ///< three per triangle, into positions
    Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
    bool hasColor = false;  ///< rgba came from the file (a DAE or OBJ material's diffuse colour)

    std::size_t triangleCount() const
    {
        return indices.size() / 3;
    }
};

/// A mesh file read at one scale: its parts, in file order. Immutable once loaded (shared between links,
/// obstacles and threads).
struct TriangleMesh
{
    std::filesystem::path path;  ///< the file it came from (empty for a mesh given inline)
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    std::vector<MeshPart> parts;
    Eigen::AlignedBox3d bounds;  ///< of every position, m

    std::size_t triangleCount() const;
    std::size_t vertexCount() const;
};

/// Reads a mesh file (STL, OBJ or DAE, by its extension, in any letter case), scaled per axis by @p scale, or
/// returns the copy read before. Collada's `<unit>` is applied; its `<up_axis>` is not (ROS and RViz read Z_UP
/// files as they are). Binary STL sizes are checked before assimp sees the file, so a header announcing a
/// billion triangles over a short body is refused without allocating for them.
/// @param what names the user of the mesh in messages ("link 'panda_link0' <collision>", "obstacles[2]").
/// @throws Error naming the file and @p what: missing or unreadable file, unsupported format, empty or corrupt
///         file, no triangles, too many triangles, a scale that is not finite and positive.
std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path &file, const Eigen::Vector3d &scale,
                                             const std::string &what);

/// A mesh given as numbers (a MoveIt `.scene` mesh, a scene's inline mesh): one part with flat normals.
/// @throws Error (citing @p what) for an index out of range, a non-finite vertex or no triangle.
std::shared_ptr<const TriangleMesh> meshFromTriangles(const std::vector<Eigen::Vector3d> &vertices,
                                                      const std::vector<std::array<std::uint32_t, 3>> &triangles,
                                                      const std::string &what);

/// The convex hull of every vertex of @p mesh (Qhull), as a mesh with outward faces.
/// @throws Error (citing @p what) when the points span no volume (a flat or degenerate mesh).
std::shared_ptr<const TriangleMesh> convexHull(const TriangleMesh &mesh, const std::string &what);

/// How many mesh files loadMesh() has read from disk since the process started (cache misses; for tests).
std::size_t meshFilesRead();

}  // namespace pathlab::core
