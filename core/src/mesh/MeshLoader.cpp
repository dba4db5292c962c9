// Mesh files through assimp, behind checks that assimp does not make (or makes only after allocating): the format
// by extension, the file's size, a binary STL's triangle count against its length. Loaded meshes are kept per
// process (one read per file, scale and version of the file).

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Mesh.h"

namespace pathlab::core
{

namespace
{

std::atomic<std::size_t> filesRead{0};

[[noreturn]] void fail(const std::filesystem::path &file, const std::string &what, const std::string &why)
{
    throw Error(formatLocation(file.string(), 0, 0, what, why));
}

std::string lowerExtension(const std::filesystem::path &file)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

/// A binary STL is 80 header bytes, a 32-bit little-endian triangle count and 50 bytes per triangle; anything
/// else must be ASCII (`solid ...`). Checked here so a header that announces a billion triangles over a short
/// body is refused before any allocation for them.
void checkStl(const std::filesystem::path &file, std::uintmax_t size, const std::string &what)
{
    if (size == 0)
        fail(file, what, "empty STL file (0 bytes)");
    std::ifstream in(file, std::ios::binary);
    char head[84] = {};
    in.read(head, static_cast<std::streamsize>(std::min<std::uintmax_t>(size, sizeof head)));
    const auto got = static_cast<std::size_t>(in.gcount());
    std::size_t first = 0;
    while (first < got && std::isspace(static_cast<unsigned char>(head[first])))
        ++first;
    const bool asciiStart = got - first >= 5 && std::strncmp(head + first, "solid", 5) == 0;
    if (got >= 84)
    {
        std::uint32_t count = 0;
        for (int i = 3; i >= 0; --i)
            count = (count << 8) | static_cast<unsigned char>(head[80 + i]);
        const std::uint64_t needed = 84 + 50 * static_cast<std::uint64_t>(count);
        // Exactly sized (some writers pad a few bytes): binary, even when the header starts with "solid".
        if (size >= needed && size - needed < 50)
        {
            if (count == 0)
                fail(file, what, "binary STL with no triangles");
            if (count > kMaxMeshTriangles)
                fail(file, what,
                     "binary STL with " + std::to_string(count) + " triangles; more than " +
                         std::to_string(kMaxMeshTriangles) + " are refused");
            return;
        }
        if (!asciiStart)
            fail(file, what,
                 "corrupt binary STL: its header announces " + std::to_string(count) + " triangles (" +
                     std::to_string(needed) + " bytes) but the file has " + std::to_string(size) + " bytes");
    }
    else if (!asciiStart)
        fail(file, what,
             "corrupt STL: " + std::to_string(size) +
                 " bytes is too short for a binary STL, and it is not ASCII "
                 "(no 'solid' at the start)");
    // ASCII: assimp parses it; a file without facets is caught as "no triangles".
}

Eigen::Vector4f diffuseOf(const aiMaterial *material, bool &found)
{
    aiColor4D c;
    found = material && material->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS;
    if (!found)
        return {0.7f, 0.7f, 0.7f, 1.0f};
    float opacity = 1.0f;
    if (material->Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity < 1.0f)
        c.a = std::min(c.a, opacity);
    return {c.r, c.g, c.b, c.a};
}

/// One assimp mesh (triangles only, after aiProcess_SortByPType) as a part, scaled; normals where the file has
/// none or a degenerate one become the face's.
MeshPart toPart(const aiMesh &mesh, const aiScene &scene, const Eigen::Vector3d &scale)
{
    MeshPart part;
    part.positions.reserve(mesh.mNumVertices);
    const Eigen::Vector3f s = scale.cast<float>();
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
    {
        const aiVector3D &p = mesh.mVertices[v];
        part.positions.emplace_back(p.x * s.x(), p.y * s.y(), p.z * s.z());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f)
    {
        const aiFace &face = mesh.mFaces[f];
        if (face.mNumIndices != 3)
            continue;
        for (int k = 0; k < 3; ++k)
            part.indices.push_back(face.mIndices[k]);
    }
    // Normals under a non-uniform scale transform by the inverse scale.
    part.normals.assign(part.positions.size(), Eigen::Vector3f::Zero());
    const Eigen::Vector3f inverse = s.cwiseInverse();
    if (mesh.mNormals)
        for (unsigned v = 0; v < mesh.mNumVertices; ++v)
        {
            const aiVector3D &n = mesh.mNormals[v];
            const Eigen::Vector3f m = Eigen::Vector3f(n.x, n.y, n.z).cwiseProduct(inverse);
            if (m.allFinite() && m.norm() > 1e-12f)
                part.normals[v] = m.normalized();
        }
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3)
    {
        const Eigen::Vector3f &a = part.positions[part.indices[t]];
        const Eigen::Vector3f face =
            (part.positions[part.indices[t + 1]] - a).cross(part.positions[part.indices[t + 2]] - a).normalized();
        for (int k = 0; k < 3; ++k)
        {
            Eigen::Vector3f &n = part.normals[part.indices[t + k]];
            if (n.isZero(0.0f) && face.allFinite())
                n = face;
        }
    }
    if (mesh.mMaterialIndex < scene.mNumMaterials)
        part.rgba = diffuseOf(scene.mMaterials[mesh.mMaterialIndex], part.hasColor);
    return part;
}

void computeBounds(TriangleMesh &mesh)
{
    mesh.bounds.setEmpty();
    for (const MeshPart &part : mesh.parts)
        for (const Eigen::Vector3f &p : part.positions)
            mesh.bounds.extend(p.cast<double>());
}

std::shared_ptr<const TriangleMesh> readMesh(const std::filesystem::path &file, std::uintmax_t size,
                                             const Eigen::Vector3d &scale, const std::string &what)
{
    const std::string ext = lowerExtension(file);
    if (ext == ".stl")
        checkStl(file, size, what);
    else if (size == 0)
        fail(file, what, "empty mesh file (0 bytes)");

    Assimp::Importer importer;
    // ROS convention: Collada files are read as written (Z up), not turned to assimp's Y up; <unit> still applies.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    // Points and lines are dropped: only triangles can collide or be drawn lit.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                           aiProcess_PreTransformVertices | aiProcess_GenSmoothNormals;
    const aiScene *scene = importer.ReadFile(file.string(), flags);
    ++filesRead;
    if (!scene)
    {
        const std::string why = importer.GetErrorString();
        // assimp's words for a file that parses but holds no geometry.
        if (why.find("No output meshes") != std::string::npos || why.find("no meshes") != std::string::npos)
            fail(file, what, "the mesh has no triangles (assimp: " + why + ")");
        fail(file, what, "cannot read mesh: " + (why.empty() ? std::string("assimp found nothing to read") : why));
    }
    // A file without geometry (a DAE with only nodes) comes back "incomplete", with a placeholder mesh of
    // degenerate triangles that assimp makes up.
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        fail(file, what, "the mesh has no triangles");
    auto mesh = std::make_shared<TriangleMesh>();
    mesh->path = file;
    mesh->scale = scale;
    std::uint64_t triangles = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    {
        const aiMesh *source = scene->mMeshes[m];
        if (!source || !(source->mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            continue;
        triangles += source->mNumFaces;
        if (triangles > kMaxMeshTriangles)
            fail(file, what, "more than " + std::to_string(kMaxMeshTriangles) + " triangles; refused");
        MeshPart part = toPart(*source, *scene, scale);
        if (part.triangleCount() > 0)
            mesh->parts.push_back(std::move(part));
    }
    if (mesh->parts.empty())
        fail(file, what, "the mesh has no triangles");
    computeBounds(*mesh);
    if (!mesh->bounds.min().allFinite() || !mesh->bounds.max().allFinite())
        fail(file, what, "the mesh has vertices that are not finite numbers");
    return mesh;
}

struct CacheKey
{
    std::string path;
    double sx, sy, sz;
    std::uintmax_t size;
    long long modified;
    bool operator<(const CacheKey &o) const
    {
        return std::tie(path, sx, sy, sz, size, modified) < std::tie(o.path, o.sx, o.sy, o.sz, o.size, o.modified);
    }
};

}  // namespace

std::size_t TriangleMesh::triangleCount() const
{
    std::size_t n = 0;
    for (const MeshPart &p : parts)
        n += p.triangleCount();
    return n;
}

std::size_t TriangleMesh::vertexCount() const
{
    std::size_t n = 0;
    for (const MeshPart &p : parts)
        n += p.positions.size();
    return n;
}

std::size_t meshFilesRead()
{
    return filesRead.load();
}

std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path &file, const Eigen::Vector3d &scale,
                                             const std::string &what)
{
    if (!scale.allFinite() || !(scale.minCoeff() > 0.0))
    {
        std::ostringstream s;
        s << scale.transpose();
        fail(file, what, "mesh scale must be finite and positive, got [" + s.str() + "]");
    }
    const std::string ext = lowerExtension(file);
    if (ext != ".stl" && ext != ".obj" && ext != ".dae")
        fail(file, what,
             "unsupported mesh format '" + (ext.empty() ? file.filename().string() : ext) +
                 "' (PathLab reads .stl, .obj and .dae)");
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status))
        fail(file, what, "mesh file not found");
    if (!std::filesystem::is_regular_file(status))
        fail(file, what, "mesh file is not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec)
        fail(file, what, "cannot read mesh file: " + ec.message());
    if (size > kMaxMeshFileBytes)
        fail(file, what,
             "mesh file is too large (" + std::to_string(size) + " bytes; the limit is " +
                 std::to_string(kMaxMeshFileBytes) + ")");
    const auto modified = std::filesystem::last_write_time(file, ec);
    CacheKey key{std::filesystem::weakly_canonical(file, ec).string(),       scale.x(), scale.y(), scale.z(), size,
                 static_cast<long long>(modified.time_since_epoch().count())};

    static std::mutex mutex;
    static std::map<CacheKey, std::shared_ptr<const TriangleMesh>> cache;
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (auto it = cache.find(key); it != cache.end())
            return it->second;
    }
    std::shared_ptr<const TriangleMesh> mesh = readMesh(file, size, scale, what);
    std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() >= 4096)  // bounded all the same: a process uses tens of meshes
        cache.clear();
    return cache.emplace(key, mesh).first->second;
}

std::shared_ptr<const TriangleMesh> meshFromTriangles(const std::vector<Eigen::Vector3d> &vertices,
                                                      const std::vector<std::array<std::uint32_t, 3>> &triangles,
                                                      const std::string &what)
{
    auto fail = [&](const std::string &why)
    {
        throw Error(formatLocation("", 0, 0, what, why));
    };
    if (triangles.empty())
        fail("the mesh has no triangles");
    if (triangles.size() > kMaxMeshTriangles)
        fail("more than " + std::to_string(kMaxMeshTriangles) + " triangles; refused");
    auto mesh = std::make_shared<TriangleMesh>();
    MeshPart part;
    // Flat shading: every triangle gets its own three vertices and its face normal.
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
        Eigen::Vector3f corner[3];
        for (int k = 0; k < 3; ++k)
        {
            const std::uint32_t i = triangles[t][static_cast<std::size_t>(k)];
            if (i >= vertices.size())
                fail("triangle " + std::to_string(t) + " names vertex " + std::to_string(i) + " of " +
                     std::to_string(vertices.size()));
            if (!vertices[i].allFinite())
                fail("vertex " + std::to_string(i) + " is not finite");
            corner[k] = vertices[i].cast<float>();
        }
        Eigen::Vector3f n = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
        n = n.norm() > 0.0f ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f::UnitZ();
        for (const Eigen::Vector3f &c : corner)
        {
            part.indices.push_back(static_cast<std::uint32_t>(part.positions.size()));
            part.positions.push_back(c);
            part.normals.push_back(n);
        }
    }
    mesh->parts.push_back(std::move(part));
    computeBounds(*mesh);
    return mesh;
}

}  // namespace pathlab::core
