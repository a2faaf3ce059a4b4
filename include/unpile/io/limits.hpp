#pragma once
// The ranges the geometry, the LPs and the physics are built for (docs/format.md,
// "Limits"): beyond them CLP and Bullet lose their precision or abort. Scene
// files and options beyond them are bad input.
namespace unpile {

inline constexpr double kMinExtent = 1e-6, kMaxExtent = 1e3;  // m: sizes, radii, heights, vertex coordinates
inline constexpr double kMaxCoordinate = 1e6;                 // m: |position| components
inline constexpr double kMinMass = 1e-3, kMaxMass = 1e5;       // kg
inline constexpr double kMaxFriction = 10.0;
inline constexpr int kMaxNesting = 256;                       // levels of JSON arrays and objects
inline constexpr int kMaxObjects = 10000;                     // entries of "objects" (as generate --objects)
inline constexpr int kMaxConvexVertices = 100000;             // points of one convex shape
inline constexpr int kMaxSegments = 1024;                     // sides of a cylinder or barrel (4096 took 2 s to build)

}  // namespace unpile
