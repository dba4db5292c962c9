#include "pathlab/render/Scene.h"

#include <utility>

namespace pathlab::render
{

Rgba paletteColor(std::size_t index)
{
    // Tableau 10 with its red and brick brown replaced (dark teal, ochre), as charts::paletteColor: red is kept
    // for collisions.
    static constexpr std::array<std::uint32_t, 10> kPalette = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0x00695c, 0x9467bd,
                                                               0x8c6d31, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
    return rgb(kPalette[index % kPalette.size()]);
}

Primitive makeBox(const Eigen::Vector3d &size, const Eigen::Isometry3d &pose, Rgba color)
{
    Primitive p;
    p.shape = Shape::Box;
    p.size = size;
    p.pose = pose;
    p.color = color;
    return p;
}

Primitive makeSphere(double radius, const Eigen::Isometry3d &pose, Rgba color)
{
    Primitive p;
    p.shape = Shape::Sphere;
    p.radius = radius;
    p.pose = pose;
    p.color = color;
    return p;
}

Primitive makeCylinder(double radius, double length, const Eigen::Isometry3d &pose, Rgba color)
{
    Primitive p;
    p.shape = Shape::Cylinder;
    p.radius = radius;
    p.length = length;
    p.pose = pose;
    p.color = color;
    return p;
}

Primitive makeMesh(std::shared_ptr<const TriangleMesh> mesh, const Eigen::Isometry3d &pose, Rgba color)
{
    Primitive p;
    p.shape = Shape::Mesh;
    p.mesh = std::move(mesh);
    p.pose = pose;
    p.color = color;
    return p;
}

Polyline makeControlPolygon(std::vector<Eigen::Vector3d> points, Rgba color, std::string label)
{
    Polyline line;
    line.points = std::move(points);
    line.color = color;
    line.widthPx = 1.5F;
    line.dashPx = 6.0F;
    line.markerSizePx = 7.0F;
    line.markerColor = color;
    line.label = std::move(label);
    return line;
}

std::vector<LegendEntry> legendEntries(const Scene &scene)
{
    std::vector<LegendEntry> entries = scene.legend.entries;
    if (!scene.legend.automatic)
        return entries;
    for (const Polyline &line : scene.polylines)
        if (!line.label.empty())
            entries.push_back(
                {line.label, line.color, line.dashPx > 0 ? LegendSwatch::DashedLine : LegendSwatch::Line});
    for (const PointSet &points : scene.pointSets)
        if (!points.label.empty())
            entries.push_back({points.label, points.color, LegendSwatch::Point});
    for (const LineSet &lines : scene.lineSets)
        if (!lines.label.empty())
            entries.push_back({lines.label, lines.color, LegendSwatch::Line});
    return entries;
}

}  // namespace pathlab::render
