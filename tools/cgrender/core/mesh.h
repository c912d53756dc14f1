// Procedural meshes for cgrender: sphere, torus, cube, plane, quad.
//
// Design note: every mesh has the same vertex layout (Vertex below), so the renderer binds
// attributes by Cg semantic without knowing which mesh it draws. Meshes are in object space,
// right-handed, y up, centred on the origin and about 2 units across (radius 1 for the
// sphere; torus major radius 0.7, minor 0.3; cube and plane span -1..1). Triangles are
// counter-clockwise seen from outside (OpenGL's default front face). The `quad` is special:
// it already lies in clip space (z = 0, w = 1, x and y in -1..1), so a fragment program can be
// rendered with no matrices at all.
//
// Texture orientation: cube side faces, sphere and torus have +v towards +y; the sphere's and
// torus's u = 0/1 seam is at -z (u = 0.5 faces +z), v = 0 at the sphere's south pole; the plane
// has u along +x and v along -z. The sphere's collapsed pole triangles are omitted (so one
// duplicate vertex at each pole is unreferenced).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cgrender {

struct Vertex {
    float position[4]; // object space, w = 1
    float normal[3];   // unit length
    float tangent[3];  // unit, along +u of texcoord
    float binormal[3]; // unit, along +v of texcoord (normal x tangent)
    float texcoord[4]; // see TexcoordMode; z = 0, w = 1 for Surface
    float color[4];    // opaque white
};

enum class TexcoordMode {
    Surface, // 2D (u, v) in 0..1 over the surface (sphere: longitude/latitude; quad: (x+1)/2,
             // (y+1)/2)
    Object,  // 3D: (position.xyz + 1) / 2, w = 1 -- for volume rendering (cube spans 0..1)
};

struct Mesh {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices; // triangle list
};

// Names accepted by makeMesh, in a stable order: quad, plane, cube, sphere, torus.
const std::vector<std::string>& meshNames();

// Builds a named mesh; nullopt for an unknown name. Tessellation is fixed (the golden images
// depend on it): sphere 64 x 32, torus 64 x 32, plane 16 x 16 quads, cube 1 quad per face.
std::optional<Mesh> makeMesh(const std::string& name, TexcoordMode mode = TexcoordMode::Surface);

} // namespace cgrender
