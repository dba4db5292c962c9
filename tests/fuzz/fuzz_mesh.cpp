// libFuzzer harness: mesh files (loadMesh: PathLab's size checks, then assimp's STL, OBJ and Collada readers). The
// input is saved as .dae when it mentions COLLADA, as .obj when it has an OBJ vertex line, else as .stl. For any input it either throws pathlab::core::Error or
// returns a mesh whose indices are in range and whose normals are finite, and whose convex hull is a mesh or an
// Error (a flat mesh has none).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "FuzzSupport.h"
#include "pathlab/core/Mesh.h"

namespace core = pathlab::core;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const char *extension = text.find("COLLADA") != std::string_view::npos                            ? ".dae" :
                            (text.rfind("v ", 0) == 0 || text.find("\nv ") != std::string_view::npos) ? ".obj" :
                                                                                                        ".stl";
    const auto file = pathlab::fuzz::writeInput(data, size, extension);
    pathlab::fuzz::expectOnlyErrors(
        [&]
        {
            const auto mesh = core::loadMesh(file, Eigen::Vector3d::Ones(), "fuzz");
            for (const core::MeshPart &part : mesh->parts)
            {
                for (std::uint32_t i : part.indices)
                    if (i >= part.positions.size())
                    {
                        std::fprintf(stderr, "pathlab fuzz: mesh index %u of %zu vertices\n", i, part.positions.size());
                        std::abort();
                    }
                for (const Eigen::Vector3f &n : part.normals)
                    if (!n.allFinite())
                    {
                        std::fprintf(stderr, "pathlab fuzz: a mesh normal is not finite\n");
                        std::abort();
                    }
            }
            (void)core::convexHull(*mesh, "fuzz");
        });
    return 0;
}
