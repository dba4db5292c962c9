#pragma once
// GLSL 3.30 core shaders, embedded so the library needs no files at run time.

namespace pathlab::render::shaders
{

// Primitives: one directional key light (Lambert + Blinn-Phong), a weak headlight so faces turned from the
// key light are not flat, and a hemisphere term (brighter facing up) so the sides of a box read apart. A
// highlighted primitive gets a bright Fresnel-like rim, visible whatever its colour.
inline constexpr const char *kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform mat3 uNormalMatrix;
out vec3 vNormal;
out vec3 vWorld;
void main()
{
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uViewProjection * world;
}
)";

inline constexpr const char *kMeshFragment = R"(#version 330 core
in vec3 vNormal;
in vec3 vWorld;
uniform vec4 uColor;
uniform vec3 uLightDirection;
uniform vec3 uEye;
uniform float uAmbient;
uniform float uDiffuse;
uniform float uHeadlight;
uniform float uSpecular;
uniform float uShininess;
uniform float uHighlight;
out vec4 fragColor;
void main()
{
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing)
        n = -n;
    vec3 l = normalize(uLightDirection);
    vec3 v = normalize(uEye - vWorld);
    float hemisphere = mix(0.8, 1.0, 0.5 + 0.5 * n.z);
    float key = max(dot(n, l), 0.0);
    float head = max(dot(n, v), 0.0);
    float spec = key > 0.0 ? pow(max(dot(n, normalize(l + v)), 0.0), uShininess) : 0.0;
    vec3 color = uColor.rgb * (uAmbient * hemisphere + uDiffuse * key + uHeadlight * head) + vec3(uSpecular * spec);
    float rim = pow(1.0 - head, 2.0);
    color = mix(color, vec3(1.0, 0.82, 0.15), uHighlight * (0.25 + 0.75 * rim));
    fragColor = vec4(min(color, vec3(1.0)), uColor.a);
}
)";

// Lines of any width: the geometry shader turns each segment into a screen-space quad one pixel wider than
// the line on every side; the fragment shader keeps the pixels within half the width of the segment (a
// capsule, so joins and ends are round) with a one-pixel soft edge. Core profiles cap glLineWidth at 1.
inline constexpr const char *kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProjection;
void main()
{
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)";

inline constexpr const char *kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 uViewport;
uniform float uWidth;
noperspective out vec2 vLocal;
flat out float vLength;
void corner(vec2 screen, vec4 clip, vec2 local, float len)
{
    gl_Position = vec4((screen / uViewport * 2.0 - 1.0) * clip.w, clip.z, clip.w);
    vLocal = local;
    vLength = len;
    EmitVertex();
}
void main()
{
    vec4 p0 = gl_in[0].gl_Position;
    vec4 p1 = gl_in[1].gl_Position;
    // Cut the part behind the camera (w <= 0) before dividing by w.
    const float eps = 1e-5;
    if (p0.w < eps && p1.w < eps)
        return;
    if (p0.w < eps)
        p0 = mix(p0, p1, (eps - p0.w) / (p1.w - p0.w));
    else if (p1.w < eps)
        p1 = mix(p1, p0, (eps - p1.w) / (p0.w - p1.w));
    vec2 s0 = (p0.xy / p0.w * 0.5 + 0.5) * uViewport;
    vec2 s1 = (p1.xy / p1.w * 0.5 + 0.5) * uViewport;
    vec2 d = s1 - s0;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 nrm = vec2(-dir.y, dir.x);
    float r = 0.5 * uWidth + 1.0;
    corner(s0 - dir * r + nrm * r, p0, vec2(-r, r), len);
    corner(s0 - dir * r - nrm * r, p0, vec2(-r, -r), len);
    corner(s1 + dir * r + nrm * r, p1, vec2(len + r, r), len);
    corner(s1 + dir * r - nrm * r, p1, vec2(len + r, -r), len);
    EndPrimitive();
}
)";

inline constexpr const char *kLineFragment = R"(#version 330 core
noperspective in vec2 vLocal;
flat in float vLength;
uniform vec4 uColor;
uniform float uWidth;
uniform float uDash;
uniform int uFringe;
out vec4 fragColor;
void main()
{
    float t = vLocal.x;
    if (uDash > 0.0 && mod(clamp(t, 0.0, vLength), 2.0 * uDash) > uDash)
        discard;
    float along = t < 0.0 ? -t : max(t - vLength, 0.0);
    float coverage = clamp(0.5 * uWidth + 0.5 - length(vec2(along, vLocal.y)), 0.0, 1.0);
    // Two passes: the core (coverage >= 1/2) opaque and depth-writing, then the soft fringe without depth
    // writes. A fringe pixel that wrote depth would make the next segment's core fail the depth test at
    // the joint and leave a pale hole in the line.
    if (uFringe == 0 ? coverage < 0.5 : (coverage >= 0.5 || coverage <= 0.0))
        discard;
    fragColor = vec4(uColor.rgb, uColor.a * (uFringe == 0 ? 1.0 : coverage));
}
)";

// Round dots of a size in pixels (point sprites), optionally with a darker ring (control-polygon markers).
inline constexpr const char *kPointVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProjection;
uniform float uSize;
void main()
{
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
    gl_PointSize = uSize + 2.0;
}
)";

inline constexpr const char *kPointFragment = R"(#version 330 core
uniform vec4 uColor;
uniform float uSize;
uniform float uRing;
out vec4 fragColor;
void main()
{
    float r = length((gl_PointCoord - 0.5) * (uSize + 2.0));
    float alpha = clamp(0.5 * uSize + 0.5 - r, 0.0, 1.0);
    if (alpha <= 0.0)
        discard;
    vec3 color = uColor.rgb;
    if (uRing > 0.0)
        color = mix(vec3(1.0), color * 0.7, smoothstep(0.5 * uSize - uRing - 0.75, 0.5 * uSize - uRing + 0.25, r));
    fragColor = vec4(color, uColor.a * alpha);
}
)";

// 2-D overlay in pixels from the top-left corner: solid rectangles (uv.x < 0) and bitmap-font glyphs.
// Axis letters carry the depth of the axis tip, so they hide behind geometry like the axis does.
inline constexpr const char *kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;  // x, y in pixels; z: depth in NDC (axis letters are depth-tested)
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec4 aColor;
uniform vec2 uViewport;
out vec2 vUv;
out vec4 vColor;
void main()
{
    gl_Position = vec4(aPosition.x / uViewport.x * 2.0 - 1.0, 1.0 - aPosition.y / uViewport.y * 2.0, aPosition.z, 1.0);
    vUv = aUv;
    vColor = aColor;
}
)";

inline constexpr const char *kOverlayFragment = R"(#version 330 core
in vec2 vUv;
in vec4 vColor;
uniform sampler2D uFont;
out vec4 fragColor;
void main()
{
    float ink = vUv.x < 0.0 ? 1.0 : texture(uFont, vUv).r;
    if (ink <= 0.0)
        discard;
    fragColor = vec4(vColor.rgb, vColor.a * ink);
}
)";

// Vertical gradient from one full-screen triangle (no vertex buffer).
inline constexpr const char *kBackgroundVertex = R"(#version 330 core
out float vHeight;
void main()
{
    vec2 corners[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
    vec2 p = corners[gl_VertexID];
    vHeight = 0.5 * p.y + 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

inline constexpr const char *kBackgroundFragment = R"(#version 330 core
in float vHeight;
uniform vec4 uTop;
uniform vec4 uBottom;
out vec4 fragColor;
void main()
{
    fragColor = mix(uBottom, uTop, clamp(vHeight, 0.0, 1.0));
}
)";

}  // namespace pathlab::render::shaders
