// Over 800 lines: Renderer::Impl owns the GL objects its uploads and draw passes all share; a split would expose them.
#include "pathlab/render/Renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <string_view>
#include <utility>

#include "BitmapFont.h"
#include "Meshes.h"
#include "Shaders.h"

namespace pathlab::render
{

namespace
{

// glad's user-pointer loader: forwards to the std::function the context owner handed in.
GLADapiproc loadThrough(void *userptr, const char *name)
{
    const auto &loader = *static_cast<const GetProcAddress *>(userptr);
    return loader(name);
}

struct GpuMesh
{
    GLuint vao = 0;
    GLuint vbo = 0;
    GLuint ebo = 0;
    GLsizei indexCount = 0;
};

// A run of vertices in the line buffer drawn with one colour and width.
struct LineBatch
{
    GLenum mode = GL_LINES;  // GL_LINES (pairs) or GL_LINE_STRIP (a polyline)
    GLint first = 0;
    GLsizei count = 0;
    Rgba color;
    float widthPx = 1.0F;
    float dashPx = 0.0F;
};

// A run of vertices in the point buffer drawn as dots of one colour and size.
struct PointBatch
{
    GLint first = 0;
    GLsizei count = 0;
    Rgba color;
    float sizePx = 4.0F;
    float ringPx = 0.0F;
};

// The overlay: quads in pixels, 6 vertices each of x, y, depth, u, v, r, g, b, a.
constexpr int kOverlayFloats = 9;
struct OverlayBuilder
{
    std::vector<float> vertices;
    float depth = 0.0F;  // NDC depth given to the quads that follow

    void quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, Rgba c)
    {
        const float corners[6][4] = {{x0, y0, u0, v0}, {x0, y1, u0, v1}, {x1, y1, u1, v1},
                                     {x0, y0, u0, v0}, {x1, y1, u1, v1}, {x1, y0, u1, v0}};
        for (const auto &k : corners)
            vertices.insert(vertices.end(), {k[0], k[1], depth, k[2], k[3], c.r, c.g, c.b, c.a});
    }
    void rect(float x, float y, float w, float h, Rgba c)
    {
        quad(x, y, x + w, y + h, -1, -1, -1, -1, c);
    }
    void frame(float x, float y, float w, float h, float t, Rgba c)
    {
        rect(x, y, w, t, c);
        rect(x, y + h - t, w, t, c);
        rect(x, y + t, t, h - 2 * t, c);
        rect(x + w - t, y + t, t, h - 2 * t, c);
    }
    // Text with its top-left corner at (x, y), magnified by an integer so glyph pixels stay crisp.
    void text(std::string_view s, float x, float y, int scale, Rgba c)
    {
        const float atlasWidth = static_cast<float>(font::kGlyphCount * font::kAdvance);
        const auto k = static_cast<float>(scale);
        for (char ch : s)
        {
            if (ch != ' ')
            {
                const float u0 = static_cast<float>(font::glyphIndex(ch) * font::kAdvance) / atlasWidth;
                const float u1 = u0 + static_cast<float>(font::kGlyphWidth) / atlasWidth;
                quad(x, y, x + font::kGlyphWidth * k, y + font::kGlyphHeight * k, u0, 0, u1, 1, c);
            }
            x += font::kAdvance * k;
        }
    }
};

void appendPoint(std::vector<float> &out, const Eigen::Vector3d &p)
{
    out.insert(out.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
}

GLsizei vertexCount(const std::vector<float> &xyz)
{
    return static_cast<GLsizei>(xyz.size() / 3);
}

constexpr Rgba kAxisColors[3] = {rgb(0xd62728), rgb(0x2ca02c), rgb(0x1f77b4)};
constexpr Rgba kTextColor = rgb(0x20262e);

}  // namespace

struct Renderer::Impl
{
    GladGLContext gl{};
    bool initialized = false;
    GlInfo info;
    Scene scene;
    Camera camera;
    bool sceneDirty = true;
    float requestedPixelRatio = 0.0F;
    float ratio = 1.0F;  // the pixel ratio of the frame being drawn

    GLuint meshProgram = 0;
    GLuint lineProgram = 0;
    GLuint pointProgram = 0;
    GLuint overlayProgram = 0;
    GLuint backgroundProgram = 0;
    GpuMesh cube;
    GpuMesh sphere;
    GpuMesh cylinder;
    /// Triangle meshes uploaded so far, holding their owner so a key is never reused while it is cached; pruned to
    /// the current scene's meshes by setScene().
    std::map<const TriangleMesh *, std::pair<std::shared_ptr<const TriangleMesh>, GpuMesh>> triangleMeshes;
    GLuint lineVao = 0;
    GLuint lineVbo = 0;
    GLuint pointVao = 0;
    GLuint pointVbo = 0;
    GLuint overlayVao = 0;
    GLuint overlayVbo = 0;
    GLuint emptyVao = 0;
    GLuint fontTexture = 0;

    std::vector<LineBatch> gridBatches;
    std::vector<LineBatch> lineBatches;
    std::vector<PointBatch> pointBatches;

    // --- set-up ---------------------------------------------------------------------------------------

    GLuint compile(GLenum type, const char *source, const char *what)
    {
        const GLuint shader = gl.CreateShader(type);
        gl.ShaderSource(shader, 1, &source, nullptr);
        gl.CompileShader(shader);
        GLint ok = GL_FALSE;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (ok != GL_TRUE)
        {
            char log[2048] = {};
            gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
            gl.DeleteShader(shader);
            throw RenderError(std::string("renderer: the ") + what + " shader does not compile: " + log);
        }
        return shader;
    }

    GLuint link(const char *what, const char *vertex, const char *fragment, const char *geometry = nullptr)
    {
        const GLuint program = gl.CreateProgram();
        std::vector<GLuint> shaders = {compile(GL_VERTEX_SHADER, vertex, what),
                                       compile(GL_FRAGMENT_SHADER, fragment, what)};
        if (geometry != nullptr)
            shaders.push_back(compile(GL_GEOMETRY_SHADER, geometry, what));
        for (GLuint s : shaders)
            gl.AttachShader(program, s);
        gl.LinkProgram(program);
        for (GLuint s : shaders)
        {
            gl.DetachShader(program, s);
            gl.DeleteShader(s);
        }
        GLint ok = GL_FALSE;
        gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
        if (ok != GL_TRUE)
        {
            char log[2048] = {};
            gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
            gl.DeleteProgram(program);
            throw RenderError(std::string("renderer: the ") + what + " program does not link: " + log);
        }
        return program;
    }

    GpuMesh upload(const mesh::MeshData &data)
    {
        GpuMesh m;
        gl.GenVertexArrays(1, &m.vao);
        gl.GenBuffers(1, &m.vbo);
        gl.GenBuffers(1, &m.ebo);
        gl.BindVertexArray(m.vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, m.vbo);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(float)),
                      data.vertices.data(), GL_STATIC_DRAW);
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
                      data.indices.data(), GL_STATIC_DRAW);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
        gl.EnableVertexAttribArray(1);
        gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                               reinterpret_cast<const void *>(3 * sizeof(float)));
        gl.BindVertexArray(0);
        m.indexCount = static_cast<GLsizei>(data.indices.size());
        return m;
    }

    void makePositionVao(GLuint &vao, GLuint &vbo)
    {
        gl.GenVertexArrays(1, &vao);
        gl.GenBuffers(1, &vbo);
        gl.BindVertexArray(vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
        gl.BindVertexArray(0);
    }

    void createResources()
    {
        meshProgram = link("mesh", shaders::kMeshVertex, shaders::kMeshFragment);
        lineProgram = link("line", shaders::kLineVertex, shaders::kLineFragment, shaders::kLineGeometry);
        pointProgram = link("point", shaders::kPointVertex, shaders::kPointFragment);
        overlayProgram = link("overlay", shaders::kOverlayVertex, shaders::kOverlayFragment);
        backgroundProgram = link("background", shaders::kBackgroundVertex, shaders::kBackgroundFragment);

        cube = upload(mesh::unitCube());
        sphere = upload(mesh::unitSphere());
        cylinder = upload(mesh::unitCylinder());
        makePositionVao(lineVao, lineVbo);
        makePositionVao(pointVao, pointVbo);

        gl.GenVertexArrays(1, &overlayVao);
        gl.GenBuffers(1, &overlayVbo);
        gl.BindVertexArray(overlayVao);
        gl.BindBuffer(GL_ARRAY_BUFFER, overlayVbo);
        const GLsizei stride = kOverlayFloats * sizeof(float);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
        gl.EnableVertexAttribArray(1);
        gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void *>(3 * sizeof(float)));
        gl.EnableVertexAttribArray(2);
        gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void *>(5 * sizeof(float)));
        gl.BindVertexArray(0);

        // Core profiles draw nothing without a bound VAO, even for the attribute-less background triangle.
        gl.GenVertexArrays(1, &emptyVao);

        const std::vector<std::uint8_t> atlas = font::atlas();
        gl.GenTextures(1, &fontTexture);
        gl.BindTexture(GL_TEXTURE_2D, fontTexture);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font::kGlyphCount * font::kAdvance, font::kGlyphHeight, 0, GL_RED,
                      GL_UNSIGNED_BYTE, atlas.data());
        // Nearest filtering at integer magnification keeps the bitmap glyphs exact.
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.BindTexture(GL_TEXTURE_2D, 0);
    }

    void deleteMesh(GpuMesh &m)
    {
        gl.DeleteVertexArrays(1, &m.vao);
        gl.DeleteBuffers(1, &m.vbo);
        gl.DeleteBuffers(1, &m.ebo);
        m = {};
    }

    void release()
    {
        if (!initialized)
            return;
        for (GLuint *p : {&meshProgram, &lineProgram, &pointProgram, &overlayProgram, &backgroundProgram})
        {
            gl.DeleteProgram(*p);
            *p = 0;
        }
        deleteMesh(cube);
        deleteMesh(sphere);
        deleteMesh(cylinder);
        for (auto &entry : triangleMeshes)
            deleteMesh(entry.second.second);
        triangleMeshes.clear();
        for (GLuint *p : {&lineVao, &pointVao, &overlayVao, &emptyVao})
        {
            gl.DeleteVertexArrays(1, p);
            *p = 0;
        }
        for (GLuint *p : {&lineVbo, &pointVbo, &overlayVbo})
        {
            gl.DeleteBuffers(1, p);
            *p = 0;
        }
        gl.DeleteTextures(1, &fontTexture);
        fontTexture = 0;
        initialized = false;
        sceneDirty = true;
    }

    // --- scene upload ---------------------------------------------------------------------------------

    void addGrid(std::vector<float> &xyz)
    {
        gridBatches.clear();
        const Grid &g = scene.grid;
        if (!g.visible || g.spacing <= 0.0 || g.size <= 0.0)
            return;
        const int lines = std::max(1, static_cast<int>(std::lround(g.size / g.spacing)));
        const double half = 0.5 * g.spacing * lines;
        const int middle = lines / 2;
        // Minor lines first, so the major ones are drawn over them where they meet.
        for (const bool major : {false, true})
        {
            LineBatch batch;
            batch.first = vertexCount(xyz);
            batch.color = major ? g.majorColor : g.minorColor;
            batch.widthPx = major ? 1.4F : 1.0F;
            for (int k = 0; k <= lines; ++k)
            {
                const bool isMajor = g.majorEvery > 0 && (k - middle) % g.majorEvery == 0;
                if (isMajor != major)
                    continue;
                const double offset = -half + k * g.spacing;
                appendPoint(xyz, g.center + Eigen::Vector3d(offset, -half, 0));
                appendPoint(xyz, g.center + Eigen::Vector3d(offset, half, 0));
                appendPoint(xyz, g.center + Eigen::Vector3d(-half, offset, 0));
                appendPoint(xyz, g.center + Eigen::Vector3d(half, offset, 0));
            }
            batch.count = vertexCount(xyz) - batch.first;
            if (batch.count > 0)
                gridBatches.push_back(batch);
        }
    }

    void uploadScene()
    {
        pruneTriangleMeshes(scene);
        std::vector<float> lineXyz;
        std::vector<float> pointXyz;
        addGrid(lineXyz);

        lineBatches.clear();
        for (const LineSet &set : scene.lineSets)
        {
            LineBatch batch{GL_LINES, vertexCount(lineXyz), 0, set.color, set.widthPx, 0.0F};
            for (const auto &edge : set.edges)
                if (edge[0] < set.vertices.size() && edge[1] < set.vertices.size())
                {
                    appendPoint(lineXyz, set.vertices[edge[0]]);
                    appendPoint(lineXyz, set.vertices[edge[1]]);
                }
            batch.count = vertexCount(lineXyz) - batch.first;
            if (batch.count > 0)
                lineBatches.push_back(batch);
        }
        for (const Polyline &line : scene.polylines)
        {
            if (line.points.size() < 2)
                continue;
            LineBatch batch{GL_LINE_STRIP, vertexCount(lineXyz), static_cast<GLsizei>(line.points.size()),
                            line.color,    line.widthPx,         line.dashPx};
            for (const Eigen::Vector3d &p : line.points)
                appendPoint(lineXyz, p);
            lineBatches.push_back(batch);
        }
        if (scene.axes.visible)
            for (int axis = 0; axis < 3; ++axis)
            {
                LineBatch batch{GL_LINES, vertexCount(lineXyz), 2, kAxisColors[axis], scene.axes.widthPx, 0.0F};
                appendPoint(lineXyz, scene.axes.pose.translation());
                appendPoint(lineXyz, scene.axes.pose * (scene.axes.length * Eigen::Vector3d::Unit(axis)));
                lineBatches.push_back(batch);
            }

        pointBatches.clear();
        for (const PointSet &set : scene.pointSets)
        {
            if (set.points.empty())
                continue;
            PointBatch batch{vertexCount(pointXyz), static_cast<GLsizei>(set.points.size()), set.color, set.sizePx,
                             0.0F};
            for (const Eigen::Vector3d &p : set.points)
                appendPoint(pointXyz, p);
            pointBatches.push_back(batch);
        }
        for (const Polyline &line : scene.polylines)
        {
            if (line.markerSizePx <= 0.0F || line.points.empty())
                continue;
            // Markers: a light centre inside a ring of the marker colour, so they stand out on the line.
            PointBatch batch{vertexCount(pointXyz), static_cast<GLsizei>(line.points.size()), line.markerColor,
                             line.markerSizePx, std::max(1.5F, 0.3F * line.markerSizePx)};
            for (const Eigen::Vector3d &p : line.points)
                appendPoint(pointXyz, p);
            pointBatches.push_back(batch);
        }

        gl.BindBuffer(GL_ARRAY_BUFFER, lineVbo);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lineXyz.size() * sizeof(float)), lineXyz.data(),
                      GL_STATIC_DRAW);
        gl.BindBuffer(GL_ARRAY_BUFFER, pointVbo);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(pointXyz.size() * sizeof(float)), pointXyz.data(),
                      GL_STATIC_DRAW);
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
        sceneDirty = false;
    }

    // --- drawing --------------------------------------------------------------------------------------

    GLint uniform(GLuint program, const char *name)
    {
        return gl.GetUniformLocation(program, name);
    }
    void setColor(GLuint program, const char *name, Rgba c)
    {
        gl.Uniform4f(uniform(program, name), c.r, c.g, c.b, c.a);
    }
    void setMatrix(GLuint program, const char *name, const Eigen::Matrix4d &m)
    {
        const Eigen::Matrix4f f = m.cast<float>();
        gl.UniformMatrix4fv(uniform(program, name), 1, GL_FALSE, f.data());
    }

    void drawBackground()
    {
        gl.Disable(GL_DEPTH_TEST);
        gl.UseProgram(backgroundProgram);
        setColor(backgroundProgram, "uTop", scene.background.top);
        setColor(backgroundProgram, "uBottom", scene.background.bottom);
        gl.BindVertexArray(emptyVao);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        gl.Enable(GL_DEPTH_TEST);
    }

    const GpuMesh &meshOf(const Primitive &p)
    {
        switch (p.shape)
        {
            case Shape::Sphere:
                return sphere;
            case Shape::Cylinder:
                return cylinder;
            case Shape::Mesh:
                return triangleMeshOf(p.mesh);
            case Shape::Box:
                break;
        }
        return cube;
    }

    const GpuMesh &triangleMeshOf(const std::shared_ptr<const TriangleMesh> &m)
    {
        auto [at, added] = triangleMeshes.try_emplace(m.get());
        if (added)
        {
            at->second.first = m;
            mesh::MeshData data{m->vertices, m->indices};
            at->second.second = upload(data);
        }
        return at->second.second;
    }

    /// Drops the GPU copies of meshes @p next no longer draws (with the context current: from uploadScene()).
    void pruneTriangleMeshes(const Scene &next)
    {
        std::set<const TriangleMesh *> used;
        for (const Primitive &p : next.primitives)
            if (p.mesh)
                used.insert(p.mesh.get());
        for (auto at = triangleMeshes.begin(); at != triangleMeshes.end();)
        {
            if (used.count(at->first) != 0U)
            {
                ++at;
                continue;
            }
            deleteMesh(at->second.second);
            at = triangleMeshes.erase(at);
        }
    }

    static Eigen::Vector3d scaleOf(const Primitive &p)
    {
        switch (p.shape)
        {
            case Shape::Sphere:
                return Eigen::Vector3d::Constant(p.radius);
            case Shape::Cylinder:
                return Eigen::Vector3d(p.radius, p.radius, p.length);
            case Shape::Mesh:
                return Eigen::Vector3d::Ones();
            case Shape::Box:
                break;
        }
        return p.size;
    }

    static bool isTranslucent(const Primitive &p)
    {
        return p.ghost || p.color.a < 1.0F;
    }

    void drawPrimitive(const Primitive &p)
    {
        const Eigen::Vector3d scale = scaleOf(p).cwiseMax(Eigen::Vector3d::Constant(1e-9));
        Eigen::Matrix4d model = p.pose.matrix();
        model.block<3, 3>(0, 0) = p.pose.linear() * scale.asDiagonal();
        // Normals transform by the inverse transpose: rotation times the inverse scale.
        const Eigen::Matrix3f normalMatrix = (p.pose.linear() * scale.cwiseInverse().asDiagonal()).cast<float>();
        Rgba color = p.color;
        if (p.ghost && color.a >= 1.0F)
            color.a = Primitive::kGhostAlpha;
        setMatrix(meshProgram, "uModel", model);
        gl.UniformMatrix3fv(uniform(meshProgram, "uNormalMatrix"), 1, GL_FALSE, normalMatrix.data());
        setColor(meshProgram, "uColor", color);
        gl.Uniform1f(uniform(meshProgram, "uHighlight"), p.highlighted ? 0.55F : 0.0F);
        if (p.shape == Shape::Mesh && (!p.mesh || p.mesh->indices.empty()))
            return;
        const GpuMesh &m = meshOf(p);
        gl.BindVertexArray(m.vao);
        gl.DrawElements(GL_TRIANGLES, m.indexCount, GL_UNSIGNED_INT, nullptr);
    }

    void useMeshProgram(const Eigen::Matrix4d &viewProjection)
    {
        const Lighting &l = scene.lighting;
        gl.UseProgram(meshProgram);
        setMatrix(meshProgram, "uViewProjection", viewProjection);
        const Eigen::Vector3f light = l.direction.normalized().cast<float>();
        gl.Uniform3f(uniform(meshProgram, "uLightDirection"), light.x(), light.y(), light.z());
        const Eigen::Vector3f eye = camera.eye.cast<float>();
        gl.Uniform3f(uniform(meshProgram, "uEye"), eye.x(), eye.y(), eye.z());
        gl.Uniform1f(uniform(meshProgram, "uAmbient"), l.ambient);
        gl.Uniform1f(uniform(meshProgram, "uDiffuse"), l.diffuse);
        gl.Uniform1f(uniform(meshProgram, "uHeadlight"), l.headlight);
        gl.Uniform1f(uniform(meshProgram, "uSpecular"), l.specular);
        gl.Uniform1f(uniform(meshProgram, "uShininess"), l.shininess);
    }

    // Each batch twice: its opaque core (writing depth if @p writeDepth), then its soft fringe (never).
    void drawLines(const std::vector<LineBatch> &batches, const Eigen::Matrix4d &viewProjection, int width, int height,
                   bool writeDepth)
    {
        if (batches.empty())
            return;
        gl.UseProgram(lineProgram);
        setMatrix(lineProgram, "uViewProjection", viewProjection);
        gl.Uniform2f(uniform(lineProgram, "uViewport"), static_cast<float>(width), static_cast<float>(height));
        gl.BindVertexArray(lineVao);
        const GLint fringe = uniform(lineProgram, "uFringe");
        for (const LineBatch &b : batches)
        {
            setColor(lineProgram, "uColor", b.color);
            gl.Uniform1f(uniform(lineProgram, "uWidth"), b.widthPx * ratio);
            gl.Uniform1f(uniform(lineProgram, "uDash"), b.dashPx * ratio);
            gl.Uniform1i(fringe, 0);
            gl.DepthMask(writeDepth ? GL_TRUE : GL_FALSE);
            gl.DrawArrays(b.mode, b.first, b.count);
            gl.Uniform1i(fringe, 1);
            gl.DepthMask(GL_FALSE);
            gl.DrawArrays(b.mode, b.first, b.count);
        }
        gl.DepthMask(GL_TRUE);
    }

    void drawPoints(const Eigen::Matrix4d &viewProjection)
    {
        if (pointBatches.empty())
            return;
        gl.UseProgram(pointProgram);
        setMatrix(pointProgram, "uViewProjection", viewProjection);
        gl.BindVertexArray(pointVao);
        for (const PointBatch &b : pointBatches)
        {
            setColor(pointProgram, "uColor", b.color);
            gl.Uniform1f(uniform(pointProgram, "uSize"), b.sizePx * ratio);
            gl.Uniform1f(uniform(pointProgram, "uRing"), b.ringPx * ratio);
            gl.DrawArrays(GL_POINTS, b.first, b.count);
        }
    }

    static float automaticPixelRatio(int height)
    {
        return static_cast<float>(std::max(1, (height + 399) / 400));
    }

    int overlayScale() const
    {
        return scene.legend.scale > 0 ? scene.legend.scale : std::max(1, static_cast<int>(std::lround(ratio)));
    }

    // Axis letters at the tips' depth: depth-tested, so a letter hides where its axis tip is hidden.
    void buildAxisLabels(OverlayBuilder &out, int width, int height)
    {
        const int scale = overlayScale();
        const auto s = static_cast<float>(scale);
        if (scene.axes.visible && scene.axes.labels)
        {
            static constexpr const char *kNames[3] = {"X", "Y", "Z"};
            const Eigen::Vector3d origin = scene.axes.pose.translation();
            const auto o = camera.project(origin, width, height);
            for (int axis = 0; axis < 3; ++axis)
            {
                const Eigen::Vector3d tip = scene.axes.pose * (1.12 * scene.axes.length * Eigen::Vector3d::Unit(axis));
                const auto p = camera.project(tip, width, height);
                if (!p || !o || (*p - *o).head<2>().norm() < 4.0 * s)  // axis seen end-on: no letter
                    continue;
                const float x = std::round(static_cast<float>(p->x()) - 2.5F * s);
                const float y = std::round(static_cast<float>(p->y()) - 3.5F * s);
                out.depth = static_cast<float>(2.0 * p->z() - 1.0);
                out.text(kNames[axis], x, y, scale, kAxisColors[axis]);
            }
        }
    }

    // Legend and caption: always on top.
    void buildPanels(OverlayBuilder &out, int width, int height)
    {
        const int scale = overlayScale();
        const auto s = static_cast<float>(scale);
        const float margin = 8.0F * s;

        const std::vector<LegendEntry> entries = legendEntries(scene);
        if (scene.legend.visible && !entries.empty())
        {
            int textWidth = 0;
            for (const LegendEntry &e : entries)
                textWidth = std::max(textWidth, font::textWidth(e.label));
            const float pad = 5.0F * s;
            const float swatch = 18.0F * s;
            const float gap = 5.0F * s;
            const float row = font::kLineHeight * s;
            const float boxW = pad + swatch + gap + static_cast<float>(textWidth) * s + pad;
            const float boxH = pad + static_cast<float>(entries.size()) * row - 2.0F * s + pad;
            const Corner c = scene.legend.corner;
            const bool right = c == Corner::TopRight || c == Corner::BottomRight;
            const bool bottom = c == Corner::BottomLeft || c == Corner::BottomRight;
            const float x0 = right ? static_cast<float>(width) - margin - boxW : margin;
            const float y0 = bottom ? static_cast<float>(height) - margin - boxH : margin;
            out.rect(x0, y0, boxW, boxH, rgb(0xffffff, 0.88F));
            out.frame(x0, y0, boxW, boxH, s, rgb(0x9aa3ad));
            for (std::size_t i = 0; i < entries.size(); ++i)
            {
                const LegendEntry &e = entries[i];
                const float top = y0 + pad + static_cast<float>(i) * row;
                const float mid = top + 3.0F * s;  // middle of a capital (rows 0..6)
                const float sx = x0 + pad;
                switch (e.swatch)
                {
                    case LegendSwatch::Line:
                        out.rect(sx, mid - s, swatch, 3.0F * s, e.color);
                        break;
                    case LegendSwatch::DashedLine:
                        for (float dx = 0; dx < swatch; dx += 6.0F * s)
                            out.rect(sx + dx, mid - s, std::min(4.0F * s, swatch - dx), 2.0F * s, e.color);
                        break;
                    case LegendSwatch::Square:
                        out.rect(sx + 4.0F * s, top - 0.5F * s, swatch - 8.0F * s, 8.0F * s, e.color);
                        break;
                    case LegendSwatch::Point:
                        out.rect(sx + swatch * 0.5F - 2.0F * s, mid - 1.5F * s, 5.0F * s, 5.0F * s, e.color);
                        break;
                }
                out.text(e.label, sx + swatch + gap, top, scale, kTextColor);
            }
        }

        if (!scene.caption.empty())
        {
            const float w = static_cast<float>(font::textWidth(scene.caption)) * s;
            const float x = margin;
            const float y = static_cast<float>(height) - margin - font::kGlyphHeight * s;
            out.rect(x - 3.0F * s, y - 3.0F * s, w + 6.0F * s, (font::kGlyphHeight + 5) * s, rgb(0xffffff, 0.7F));
            out.text(scene.caption, x, y, scale, kTextColor);
        }
    }

    void drawOverlay(int width, int height)
    {
        OverlayBuilder overlay;
        buildAxisLabels(overlay, width, height);
        const auto labelVertices = static_cast<GLsizei>(overlay.vertices.size() / kOverlayFloats);
        overlay.depth = -1.0F;
        buildPanels(overlay, width, height);
        if (overlay.vertices.empty())
            return;
        gl.Disable(GL_CULL_FACE);
        gl.DepthMask(GL_FALSE);
        gl.UseProgram(overlayProgram);
        gl.Uniform2f(uniform(overlayProgram, "uViewport"), static_cast<float>(width), static_cast<float>(height));
        gl.Uniform1i(uniform(overlayProgram, "uFont"), 0);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, fontTexture);
        gl.BindVertexArray(overlayVao);
        gl.BindBuffer(GL_ARRAY_BUFFER, overlayVbo);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(overlay.vertices.size() * sizeof(float)),
                      overlay.vertices.data(), GL_STREAM_DRAW);
        const auto allVertices = static_cast<GLsizei>(overlay.vertices.size() / kOverlayFloats);
        gl.Enable(GL_DEPTH_TEST);
        gl.DrawArrays(GL_TRIANGLES, 0, labelVertices);
        gl.Disable(GL_DEPTH_TEST);
        gl.DrawArrays(GL_TRIANGLES, labelVertices, allVertices - labelVertices);
        gl.DepthMask(GL_TRUE);
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
        gl.BindTexture(GL_TEXTURE_2D, 0);
    }

    void draw(int framebufferId, int width, int height)
    {
        while (gl.GetError() != GL_NO_ERROR)  // errors left by other code (Qt) are not ours to report
        {
        }
        if (sceneDirty)
            uploadScene();
        ratio = requestedPixelRatio > 0.0F ? requestedPixelRatio : automaticPixelRatio(height);

        gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebufferId));
        gl.Viewport(0, 0, width, height);
        gl.Disable(GL_SCISSOR_TEST);
        gl.Disable(GL_STENCIL_TEST);
        gl.Disable(GL_DITHER);  // dithering would make images depend on the driver's pattern
        gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        gl.DepthMask(GL_TRUE);
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LEQUAL);
        gl.Enable(GL_PROGRAM_POINT_SIZE);
        gl.ClearDepth(1.0);
        const Rgba bg = scene.background.top;
        gl.ClearColor(bg.r, bg.g, bg.b, 1.0F);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        // Alpha of the target stays 1 (ONE for the destination's alpha), so PNGs and Qt's compositing see
        // an opaque image even where translucent things were blended.
        gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        gl.Disable(GL_BLEND);

        drawBackground();

        const Eigen::Matrix4d viewProjection = camera.viewProjectionMatrix(width, height);
        const Eigen::Matrix4d view = camera.viewMatrix();

        // Opaque primitives, back faces culled (every primitive is a closed, outward-facing mesh).
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_BACK);
        gl.FrontFace(GL_CCW);
        useMeshProgram(viewProjection);
        for (const Primitive &p : scene.primitives)
            if (!isTranslucent(p))
                drawPrimitive(p);
        gl.Disable(GL_CULL_FACE);

        // Lines and dots blend their soft edges. The grid is depth-tested (hidden under obstacles) but writes
        // no depth, so paths lying on the floor (planar scenes at z = 0) are never lost in it.
        gl.Enable(GL_BLEND);
        drawLines(gridBatches, viewProjection, width, height, false);
        drawLines(lineBatches, viewProjection, width, height, true);
        drawPoints(viewProjection);

        // Ghosts: far to near, front faces only, no depth writes, so each shows what is behind it.
        std::vector<const Primitive *> translucent;
        for (const Primitive &p : scene.primitives)
            if (isTranslucent(p))
                translucent.push_back(&p);
        std::stable_sort(translucent.begin(), translucent.end(),
                         [&view](const Primitive *a, const Primitive *b) {
                             return (view * a->pose.translation().homogeneous()).z() <
                                    (view * b->pose.translation().homogeneous()).z();
                         });
        if (!translucent.empty())
        {
            gl.Enable(GL_CULL_FACE);
            gl.DepthMask(GL_FALSE);
            useMeshProgram(viewProjection);
            for (const Primitive *p : translucent)
                drawPrimitive(*p);
            gl.DepthMask(GL_TRUE);
            gl.Disable(GL_CULL_FACE);
        }

        drawOverlay(width, height);

        gl.Disable(GL_BLEND);
        gl.Enable(GL_DEPTH_TEST);
        gl.BindVertexArray(0);
        gl.UseProgram(0);

        const GLenum error = gl.GetError();
        if (error != GL_NO_ERROR)
        {
            char text[96];
            std::snprintf(text, sizeof text, "renderer: GL error 0x%04x while drawing", static_cast<unsigned>(error));
            throw RenderError(text);
        }
    }
};

// --- Framebuffer -------------------------------------------------------------------------------------------

Framebuffer::Framebuffer(Renderer &renderer, int width, int height)
  : renderer_(renderer), width_(width), height_(height)
{
    if (!renderer.isInitialized())
        throw RenderError("framebuffer: the renderer is not initialised");
    if (width < 1 || height < 1)
        throw RenderError("framebuffer: size " + std::to_string(width) + "x" + std::to_string(height));
    GladGLContext &gl = renderer.impl_->gl;
    GLint previous = 0;
    gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    gl.GenFramebuffers(1, &framebuffer_);
    gl.GenRenderbuffers(1, &colorBuffer_);
    gl.GenRenderbuffers(1, &depthBuffer_);
    gl.BindRenderbuffer(GL_RENDERBUFFER, colorBuffer_);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depthBuffer_);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depthBuffer_);
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (status != GL_FRAMEBUFFER_COMPLETE)
    {
        gl.DeleteFramebuffers(1, &framebuffer_);
        gl.DeleteRenderbuffers(1, &colorBuffer_);
        gl.DeleteRenderbuffers(1, &depthBuffer_);
        char text[96];
        std::snprintf(text, sizeof text, "framebuffer: incomplete (status 0x%04x)", static_cast<unsigned>(status));
        throw RenderError(text);
    }
}

Framebuffer::~Framebuffer()
{
    if (!renderer_.isInitialized())
        return;  // the renderer released its context's objects; ours went with the context
    GladGLContext &gl = renderer_.impl_->gl;
    gl.DeleteFramebuffers(1, &framebuffer_);
    gl.DeleteRenderbuffers(1, &colorBuffer_);
    gl.DeleteRenderbuffers(1, &depthBuffer_);
}

// --- Renderer ----------------------------------------------------------------------------------------------

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}

Renderer::~Renderer()
{
    impl_->release();
}

void Renderer::initialize(const GetProcAddress &loader)
{
    if (!loader)
        throw RenderError("renderer: no getProcAddress given");
    impl_->release();
    Impl &d = *impl_;
    d.gl = {};
    const int version = gladLoadGLContextUserPtr(&d.gl, &loadThrough, const_cast<GetProcAddress *>(&loader));
    if (version == 0)
        throw RenderError("renderer: no OpenGL functions could be loaded (is a context current?)");
    d.info.major = GLAD_VERSION_MAJOR(version);
    d.info.minor = GLAD_VERSION_MINOR(version);
    const auto text = [&d](GLenum name)
    {
        const GLubyte *s = d.gl.GetString != nullptr ? d.gl.GetString(name) : nullptr;
        return s != nullptr ? std::string(reinterpret_cast<const char *>(s)) : std::string{};
    };
    d.info.renderer = text(GL_RENDERER);
    d.info.version = text(GL_VERSION);
    if (d.gl.VERSION_3_3 == 0)
        throw RenderError("renderer: OpenGL 3.3 is required, the context offers " + d.info.version + " (" +
                          d.info.renderer + ")");
    d.createResources();
    d.initialized = true;
    d.sceneDirty = true;
    if (d.gl.GetError() != GL_NO_ERROR)
    {
        d.release();
        throw RenderError("renderer: GL error while creating shaders and buffers");
    }
}

bool Renderer::isInitialized() const
{
    return impl_->initialized;
}

void Renderer::releaseGl()
{
    impl_->release();
}

const GlInfo &Renderer::glInfo() const
{
    return impl_->info;
}

void Renderer::setScene(Scene scene)
{
    impl_->scene = std::move(scene);
    impl_->sceneDirty = true;
}

const Scene &Renderer::scene() const
{
    return impl_->scene;
}

void Renderer::setCamera(const Camera &camera)
{
    impl_->camera = camera;
}

const Camera &Renderer::camera() const
{
    return impl_->camera;
}

void Renderer::setPixelRatio(float ratio)
{
    impl_->requestedPixelRatio = std::max(ratio, 0.0F);
}

float Renderer::pixelRatio() const
{
    return impl_->requestedPixelRatio;
}

void Renderer::render(int framebufferId, int width, int height)
{
    if (!impl_->initialized)
        throw RenderError("renderer: render() before initialize()");
    if (width < 1 || height < 1)
        return;
    impl_->draw(framebufferId, width, height);
}

Image Renderer::readPixels(int framebufferId, int width, int height)
{
    if (!impl_->initialized)
        throw RenderError("renderer: readPixels() before initialize()");
    GladGLContext &gl = impl_->gl;
    Image image = Image::filled(width, height, {0, 0, 0, 0});
    if (image.empty())
        return image;
    GLint previous = 0;
    gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(framebufferId));
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> bottomUp(image.rgba.size());
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
    // GL's row 0 is the bottom one; the image's is the top. The one flip of this read-back path.
    const std::size_t rowBytes = static_cast<std::size_t>(width) * 4;
    for (int row = 0; row < height; ++row)
        std::memcpy(image.rgba.data() + static_cast<std::size_t>(row) * rowBytes,
                    bottomUp.data() + static_cast<std::size_t>(height - 1 - row) * rowBytes, rowBytes);
    return image;
}

}  // namespace pathlab::render
