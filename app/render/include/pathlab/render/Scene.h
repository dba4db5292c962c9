#pragma once
/// @file
/// What the renderer draws, as plain aggregates with Eigen types: primitives (robot links, obstacles, start
/// and goal ghosts), polylines (tool paths, the Bézier control polygon), point sets (A*'s expanded nodes),
/// line sets (a sampling planner's tree), floor grid, axes, legend and background.
///
/// These types know nothing of PathLab's core: the caller (CLI, GUI) converts its scene and results into a
/// render::Scene. Units are whatever the caller uses (PathLab: metres); only sizes in pixels say so (`Px`).
/// World frame: z up, as in URDF.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pathlab::render
{

/// A colour with straight (not premultiplied) alpha, each channel in [0, 1], sRGB as written.
struct Rgba
{
    float r = 1.0F;
    float g = 1.0F;
    float b = 1.0F;
    float a = 1.0F;

    bool operator==(const Rgba &) const = default;
};

/// A colour from 0xRRGGBB, e.g. `rgb(0x1f77b4)`.
constexpr Rgba rgb(std::uint32_t hex, float alpha = 1.0F)
{
    return {static_cast<float>((hex >> 16U) & 0xffU) / 255.0F, static_cast<float>((hex >> 8U) & 0xffU) / 255.0F,
            static_cast<float>(hex & 0xffU) / 255.0F, alpha};
}

/// The i-th colour (cycling) of a qualitative palette with good contrast on a light background, so that each
/// planner keeps one colour across images (Tableau 10 with red and brown replaced, red being the collision
/// colour: blue, orange, green, dark teal, purple, ...).
Rgba paletteColor(std::size_t index);

/// Shape of a Primitive.
enum class Shape
{
    Box,
    Sphere,
    Cylinder,
    Mesh  ///< Primitive::mesh's triangles
};

/// Triangles with per-vertex normals in their own frame (a robot link's visual mesh), uploaded to the GPU once per
/// object and drawn as often as primitives refer to it: share one between frames and primitives.
struct TriangleMesh
{
    std::vector<float> vertices;         ///< x y z nx ny nz per vertex; normals unit length
    std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise seen from outside
    Eigen::AlignedBox3d bounds;          ///< of every vertex (camera framing)
};

/// A box, sphere or cylinder centred on its pose (URDF, FCL and MoveIt conventions), or a triangle mesh placed by it.
struct Primitive
{
    Shape shape = Shape::Box;
    Eigen::Vector3d size = Eigen::Vector3d::Constant(0.1);  ///< Box: full edge lengths along local x, y, z
    double radius = 0.05;                                   ///< Sphere and Cylinder
    double length = 0.1;                                    ///< Cylinder: along local z
    std::shared_ptr<const TriangleMesh> mesh;               ///< Mesh: the triangles (unscaled: the pose places them)
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Rgba color = rgb(0xb0b4bc);
    /// Translucent ghost (start and goal poses): drawn after all opaque geometry, back to front, without
    /// depth writes, so what is behind it stays visible. Opacity is `color.a`, or kGhostAlpha if that is 1.
    bool ghost = false;
    /// Drawn with a bright rim (e.g. a link in collision, the selected obstacle).
    bool highlighted = false;
    std::string name;  ///< not drawn; lets callers find what they added

    /// Opacity used when a ghost's colour is fully opaque.
    static constexpr float kGhostAlpha = 0.35F;
};

/// A box with edge lengths @p size.
Primitive makeBox(const Eigen::Vector3d &size, const Eigen::Isometry3d &pose, Rgba color);
/// A sphere of radius @p radius.
Primitive makeSphere(double radius, const Eigen::Isometry3d &pose, Rgba color);
/// A cylinder of @p radius and @p length along the pose's local z.
Primitive makeCylinder(double radius, double length, const Eigen::Isometry3d &pose, Rgba color);
/// The triangles of @p mesh placed by @p pose.
Primitive makeMesh(std::shared_ptr<const TriangleMesh> mesh, const Eigen::Isometry3d &pose, Rgba color);

/// A connected line through points (a planner's tool path), drawn with a constant width in pixels and round
/// joins. With markers it is the Bézier control polygon: see makeControlPolygon().
struct Polyline
{
    std::vector<Eigen::Vector3d> points;
    Rgba color = rgb(0x1f77b4);
    float widthPx = 2.5F;
    float dashPx = 0.0F;        ///< > 0: dashes and gaps of this many pixels (restarting at each vertex)
    float markerSizePx = 0.0F;  ///< > 0: a round marker of this diameter on every point
    Rgba markerColor = rgb(0x1f77b4);
    std::string label;  ///< non-empty: an entry in the automatic legend
};

/// The Bézier control polygon: thin dashed lines between the control points, a marker on each.
Polyline makeControlPolygon(std::vector<Eigen::Vector3d> points, Rgba color, std::string label = {});

/// Loose points of one colour (e.g. the lattice nodes A* expanded), drawn as round dots.
struct PointSet
{
    std::vector<Eigen::Vector3d> points;
    Rgba color = rgb(0x7f7f7f);
    float sizePx = 4.0F;  ///< diameter
    std::string label;    ///< non-empty: an entry in the automatic legend
};

/// Segments between indexed vertices (a sampling planner's tree: PlannerData's vertices and edges).
struct LineSet
{
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 2>> edges;  ///< indices into vertices; out-of-range edges are skipped
    Rgba color = rgb(0x9aa3ad);
    float widthPx = 1.0F;
    std::string label;  ///< non-empty: an entry in the automatic legend
};

/// A square floor grid in the plane z = center.z(), with a darker line every `majorEvery` lines.
struct Grid
{
    bool visible = true;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double size = 1.0;      ///< full edge length of the square
    double spacing = 0.05;  ///< between adjacent lines
    int majorEvery = 5;     ///< 0: no major lines
    Rgba minorColor = rgb(0xc9ced6);
    Rgba majorColor = rgb(0xa3abb7);
};

/// Coordinate axes (x red, y green, z blue) at a pose, with X/Y/Z letters at their tips.
struct Axes
{
    bool visible = true;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    double length = 0.15;
    float widthPx = 3.0F;
    bool labels = true;
};

/// How a legend entry's swatch is drawn.
enum class LegendSwatch
{
    Line,
    DashedLine,
    Square,
    Point
};

/// One legend row: a swatch and its label.
struct LegendEntry
{
    std::string label;
    Rgba color;
    LegendSwatch swatch = LegendSwatch::Line;
};

/// A corner of the image.
enum class Corner
{
    TopLeft,
    TopRight,
    BottomLeft,
    BottomRight
};

/// A boxed list of colour swatches with labels, drawn over the image with the built-in bitmap font (printable
/// ASCII; anything else shows as '?'), so no installed fonts are involved.
struct Legend
{
    bool visible = true;
    /// Append an entry for every labelled polyline, point set and line set, after `entries`.
    bool automatic = true;
    std::vector<LegendEntry> entries;
    Corner corner = Corner::TopRight;
    int scale = 0;  ///< integer font magnification; 0: the renderer's pixel ratio, rounded (at least 1)
};

/// A vertical gradient behind everything (equal colours: a flat background).
struct Background
{
    Rgba top = rgb(0xdfe6ee);
    Rgba bottom = rgb(0xf7f8fa);
};

/// One directional light plus a weak headlight; enough for box faces to read as 3-D.
struct Lighting
{
    /// Towards the light, world frame: from above, in front (-y) and to the right (+x), so the three faces
    /// of a box seen from the iso view get three different shades.
    Eigen::Vector3d direction = Eigen::Vector3d(0.35, -0.55, 1.0);
    float ambient = 0.35F;
    float diffuse = 0.55F;
    float headlight = 0.25F;  ///< Lambert term from the camera, lifts faces turned from the light
    float specular = 0.12F;
    float shininess = 32.0F;
};

/// Everything one image shows.
struct Scene
{
    Background background;
    Lighting lighting;
    Grid grid;
    Axes axes;
    std::vector<Primitive> primitives;
    std::vector<Polyline> polylines;
    std::vector<PointSet> pointSets;
    std::vector<LineSet> lineSets;
    Legend legend;
    std::string caption;  ///< non-empty: one line of text at the bottom-left corner (scene name, planner)
};

/// The legend's rows: explicit entries, then (if automatic) one per labelled polyline, point set, line set.
std::vector<LegendEntry> legendEntries(const Scene &scene);

}  // namespace pathlab::render
