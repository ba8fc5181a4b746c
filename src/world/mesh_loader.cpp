#include "gridnbv/world/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

TriangleMesh load_mesh_file(const std::string& path, const MeshLoadSettings& s) {
  if (!(s.unit_scale > 0) || !std::isfinite(s.unit_scale))
    throw Error(path, "unit_scale must be > 0");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                  aiProcess_SortByPType | aiProcess_FindInvalidData);
  if (!scene || !scene->mRootNode)
    throw Error(path, std::string("cannot read mesh: ") + importer.GetErrorString());
  TriangleMesh mesh;
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();
  if (s.up_axis == UpAxis::kY) axes << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // (x, y, z) -> (x, -z, y)
  const float k = static_cast<float>(s.unit_scale);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int off = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      const Vec3f q = axes * Vec3f(p.x, p.y, p.z) * k;
      if (!q.allFinite()) throw Error(path, "vertex with a non-finite coordinate");
      mesh.vertices.push_back(q);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.emplace_back(off + static_cast<int>(face.mIndices[0]),
                                  off + static_cast<int>(face.mIndices[1]),
                                  off + static_cast<int>(face.mIndices[2]));
    }
  }
  if (mesh.empty()) throw Error(path, "the file holds no triangles");
  return mesh;
}

World load_mesh_world(const std::string& path, const MeshLoadSettings& s) {
  World w;
  w.name = std::filesystem::path(path).stem().string();
  w.mesh = load_mesh_file(path, s);
  settle_mesh_floor(w, std::nullopt, s.floor, path);
  return w;
}

}  // namespace gridnbv
