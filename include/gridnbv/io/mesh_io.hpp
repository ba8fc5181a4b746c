#pragma once
#include <string>

#include "gridnbv/core/mesh.hpp"

namespace gridnbv {

// Exports a mesh by extension: .ply (binary little-endian) or .obj. Written atomically.
void write_mesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace gridnbv
