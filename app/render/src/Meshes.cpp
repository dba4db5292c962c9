#include "Meshes.h"

#include <array>
#include <cmath>

namespace pathlab::render::mesh
{

namespace
{

constexpr double kPi = 3.14159265358979323846;

std::uint32_t addVertex(MeshData &mesh, double x, double y, double z, double nx, double ny, double nz)
{
    const auto index = static_cast<std::uint32_t>(mesh.vertices.size() / 6);
    for (double v : {x, y, z, nx, ny, nz})
        mesh.vertices.push_back(static_cast<float>(v));
    return index;
}

}  // namespace

MeshData unitCube()
{
    // For each face: the normal n and in-face axes u, v with u x v = n, so corners -u-v, +u-v, +u+v, -u+v
    // run counter-clockwise seen from outside.
    struct Face
    {
        std::array<int, 3> n, u, v;
    };
    static constexpr std::array<Face, 6> kFaces = {{
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
    }};
    MeshData mesh;
    for (const Face &f : kFaces)
    {
        std::array<std::uint32_t, 4> corner{};
        static constexpr std::array<std::array<double, 2>, 4> kSigns = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
        for (std::size_t k = 0; k < 4; ++k)
        {
            double p[3];
            for (std::size_t a = 0; a < 3; ++a)
                p[a] = 0.5 * (f.n[a] + kSigns[k][0] * f.u[a] + kSigns[k][1] * f.v[a]);
            corner[k] = addVertex(mesh, p[0], p[1], p[2], f.n[0], f.n[1], f.n[2]);
        }
        mesh.indices.insert(mesh.indices.end(), {corner[0], corner[1], corner[2], corner[0], corner[2], corner[3]});
    }
    return mesh;
}

MeshData unitSphere(int stacks, int slices)
{
    MeshData mesh;
    for (int i = 0; i <= stacks; ++i)
    {
        const double phi = kPi * i / stacks;  // from the +z pole
        for (int j = 0; j <= slices; ++j)
        {
            const double theta = 2.0 * kPi * j / slices;
            const double x = std::sin(phi) * std::cos(theta);
            const double y = std::sin(phi) * std::sin(theta);
            const double z = std::cos(phi);
            addVertex(mesh, x, y, z, x, y, z);
        }
    }
    const auto row = static_cast<std::uint32_t>(slices + 1);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(stacks); ++i)
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j)
        {
            // a above b (z decreasing), j increasing to the right seen from outside: a, b, c is CCW.
            const std::uint32_t a = i * row + j;
            const std::uint32_t b = a + row;
            const std::uint32_t c = b + 1;
            const std::uint32_t d = a + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
    return mesh;
}

MeshData unitCylinder(int slices)
{
    MeshData mesh;
    // Side: a ring at the top and one at the bottom with radial normals.
    const auto side = static_cast<std::uint32_t>(mesh.vertices.size() / 6);
    for (int j = 0; j <= slices; ++j)
    {
        const double theta = 2.0 * kPi * j / slices;
        const double x = std::cos(theta);
        const double y = std::sin(theta);
        addVertex(mesh, x, y, 0.5, x, y, 0.0);
        addVertex(mesh, x, y, -0.5, x, y, 0.0);
    }
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j)
    {
        const std::uint32_t a = side + 2 * j;  // top
        const std::uint32_t b = a + 1;         // bottom
        const std::uint32_t c = a + 3;         // next bottom
        const std::uint32_t d = a + 2;         // next top
        mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
    // Caps: fans around their centres with flat normals.
    for (const double z : {0.5, -0.5})
    {
        const std::uint32_t center = addVertex(mesh, 0, 0, z, 0, 0, z > 0 ? 1 : -1);
        for (int j = 0; j <= slices; ++j)
        {
            const double theta = 2.0 * kPi * j / slices;
            addVertex(mesh, std::cos(theta), std::sin(theta), z, 0, 0, z > 0 ? 1 : -1);
        }
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j)
        {
            const std::uint32_t p = center + 1 + j;
            if (z > 0)
                mesh.indices.insert(mesh.indices.end(), {center, p, p + 1});
            else
                mesh.indices.insert(mesh.indices.end(), {center, p + 1, p});
        }
    }
    return mesh;
}

}  // namespace pathlab::render::mesh
