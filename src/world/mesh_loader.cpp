#include "gridnbv/world/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml2.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/isolated_call.hpp"

namespace gridnbv {

namespace {

std::string lower_ext(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// Assimp 5.2's COLLADA reader allocates without bound or crashes on malformed number lists and
// counts (fuzz/fuzz_mesh: 16 GB for a 15 KB file, a SIGSEGV for count="\xb68"): the file must be
// well-formed XML whose counts are counts, whose number lists hold numbers only, as many as their
// count says, and no index beyond any list.
void check_collada(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error(path, std::string("not well-formed COLLADA (XML): ") + doc.ErrorStr());
  std::vector<const tinyxml2::XMLElement*> todo = {doc.RootElement()};
  while (!todo.empty()) {
    const tinyxml2::XMLElement* e = todo.back();
    todo.pop_back();
    if (!e) continue;
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
    const std::string tag = e->Name();
    for (const char* a : {"count", "stride", "offset", "set"})  // Assimp reads them unchecked
      if (const char* v = e->Attribute(a);
          v && (!*v || std::string(v).find_first_not_of("0123456789") != std::string::npos))
        throw Error(path, "line " + std::to_string(e->GetLineNum()) + ": <" + tag + "> " + a +
                              " '" + std::string(v).substr(0, 20) + "' is not a count");
    const bool ints = tag == "p" || tag == "vcount" || tag == "v" || tag == "int_array";
    if (!ints && tag != "float_array") continue;
    const char* text = e->GetText() ? e->GetText() : "";
    std::uint64_t tokens = 0;
    bool in_token = false;
    for (const char* q = text; *q; ++q) {
      const char c = *q;
      const bool space = c == ' ' || c == '\t' || c == '\r' || c == '\n';
      const bool ok = std::isdigit(static_cast<unsigned char>(c)) ||
                      (!ints && (c == '.' || c == 'e' || c == 'E' || c == '+')) || c == '-';
      if (!space && !ok)
        throw Error(path, "line " + std::to_string(e->GetLineNum()) + ": <" + tag +
                              "> holds something other than numbers");
      tokens += !space && !in_token;
      in_token = !space;
    }
    if ((tag == "float_array" || tag == "int_array") && !e->Attribute("count"))
      throw Error(path,
                  "line " + std::to_string(e->GetLineNum()) + ": <" + tag + "> without its count");
    if (const char* n = e->Attribute("count");
        n && std::strtoull(n, nullptr, 10) != tokens && tag != "p")
      throw Error(path, "line " + std::to_string(e->GetLineNum()) + ": <" + tag + "> count " + n +
                            " but " + std::to_string(tokens) + " numbers");
    // Indices below 10^8, a polygon's corners (vcount) below 10^5: Assimp sizes its buffers by
    // them before it checks them (11 GB for one vcount of 50 digits).
    const unsigned long long most = tag == "vcount" ? 100'000ull : 100'000'000ull;
    if (ints)
      for (const char* q = text; *q;) {
        char* end = nullptr;
        const unsigned long long v = std::strtoull(q, &end, 10);
        if (end == q) break;
        if (v > most || end - q > 12)
          throw Error(path, "line " + std::to_string(e->GetLineNum()) + ": <" + tag + "> value " +
                                std::string(q, std::min<std::ptrdiff_t>(end - q, 20)) +
                                " beyond any mesh");
        q = end;
      }
  }
}

// Assimp itself, in the child process of load_mesh_file.
TriangleMesh read_with_assimp(const std::string& path, const MeshLoadSettings& s,
                              const WorldLimits& l) {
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
    if (mesh.num_triangles() + am->mNumFaces > l.max_mesh_triangles ||
        mesh.vertices.size() + am->mNumVertices > 3 * l.max_mesh_triangles)
      throw Error(path, "more than limits.max_mesh_triangles (" +
                            std::to_string(l.max_mesh_triangles) + ") triangles");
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
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= am->mNumVertices)
          throw Error(path, "a face refers to vertex " + std::to_string(face.mIndices[k]) +
                                " of a mesh of " + std::to_string(am->mNumVertices));
      mesh.triangles.emplace_back(off + static_cast<int>(face.mIndices[0]),
                                  off + static_cast<int>(face.mIndices[1]),
                                  off + static_cast<int>(face.mIndices[2]));
    }
  }
  return mesh;
}

// The child's answer: vertex and triangle counts, then their floats and indices.
std::string to_bytes(const TriangleMesh& m) {
  const std::uint64_t n[2] = {m.vertices.size(), m.triangles.size()};
  std::string b(sizeof n + n[0] * 3 * sizeof(float) + n[1] * 3 * sizeof(int), '\0');
  char* q = b.data();
  std::memcpy(q, n, sizeof n), q += sizeof n;
  for (const Vec3f& v : m.vertices) std::memcpy(q, v.data(), 3 * sizeof(float)), q += 12;
  for (const Eigen::Vector3i& t : m.triangles) std::memcpy(q, t.data(), 3 * sizeof(int)), q += 12;
  return b;
}

TriangleMesh from_bytes(const std::string& b, const std::string& path) {
  std::uint64_t n[2];
  if (b.size() < sizeof n) throw Error(path, "the mesh reader answered garbage");
  std::memcpy(n, b.data(), sizeof n);
  if (n[0] > b.size() / 12 || n[1] > b.size() / 12 || b.size() != sizeof n + 12 * (n[0] + n[1]))
    throw Error(path, "the mesh reader answered garbage");
  TriangleMesh m;
  m.vertices.resize(n[0]);
  m.triangles.resize(n[1]);
  const char* q = b.data() + sizeof n;
  for (Vec3f& v : m.vertices) std::memcpy(v.data(), q, 12), q += 12;
  for (Eigen::Vector3i& t : m.triangles) {
    std::memcpy(t.data(), q, 12), q += 12;
    if (t.minCoeff() < 0 || static_cast<std::uint64_t>(t.maxCoeff()) >= n[0])
      throw Error(path, "the mesh reader answered garbage");
  }
  return m;
}

}  // namespace

TriangleMesh load_mesh_file(const std::string& path, const MeshLoadSettings& s,
                            const WorldLimits& l) {
  if (!(s.unit_scale > 0) || !std::isfinite(s.unit_scale))
    throw Error(path, "unit_scale must be > 0");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  if (lower_ext(path) == ".dae") check_collada(path);
  // Assimp 5.2 crashes, hangs or allocates without bound on some malformed files that no check
  // here catches (fuzz/fuzz_mesh): it reads in a child process under limits.mesh_reader_*.
  const IsolationLimits iso{l.mesh_reader_memory_mb, l.mesh_reader_timeout_s,
                            "limits.mesh_reader_memory_mb", "limits.mesh_reader_timeout_s"};
  const std::uint64_t max_bytes = 16 + 48 * l.max_mesh_triangles;
  TriangleMesh mesh =
      from_bytes(call_isolated(
                     path, [&] { return to_bytes(read_with_assimp(path, s, l)); }, iso, max_bytes),
                 path);
  if (mesh.empty()) throw Error(path, "the file holds no triangles");
  return mesh;
}

World load_mesh_world(const std::string& path, const MeshLoadSettings& s, const WorldLimits& l) {
  World w;
  w.name = std::filesystem::path(path).stem().string();
  w.mesh = load_mesh_file(path, s, l);
  check_world_extent(w.mesh, path, l);  // before rasters over its extent
  settle_mesh_floor(w, std::nullopt, s.floor, path);
  return w;
}

}  // namespace gridnbv
