#pragma once
// Unit meshes for the primitives, generated procedurally; each Primitive scales one of them in its model
// matrix. Counter-clockwise front faces, outward normals, interleaved position (3 floats) + normal (3).

#include <cstdint>
#include <vector>

namespace pathlab::render::mesh
{

struct MeshData
{
    std::vector<float> vertices;  // x y z nx ny nz per vertex
    std::vector<std::uint32_t> indices;
};

/// Cube of edge 1 centred on the origin, flat-shaded (4 vertices per face).
MeshData unitCube();
/// Sphere of radius 1, smooth normals.
MeshData unitSphere(int stacks = 24, int slices = 40);
/// Cylinder of radius 1 from z = -0.5 to 0.5, smooth sides, flat caps.
MeshData unitCylinder(int slices = 48);

}  // namespace pathlab::render::mesh
