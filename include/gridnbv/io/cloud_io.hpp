#pragma once
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

// Point cloud files (docs/point-cloud-io.md). Fields read and written: x y z, line, beam, range,
// returned, intensity (also read as scalar_intensity or intensities). Other fields (normals,
// colours, ...) are skipped and named in `ignored_fields`. Every malformed input throws Error
// naming the file: missing, truncated, a header promising more data than the file holds, a NaN
// coordinate, an unknown field type, bad compression.
struct CloudReadResult {
  PointCloud cloud;
  std::vector<std::string> ignored_fields;
};

enum class PlyFormat { kAscii, kBinaryLittleEndian };
enum class PcdFormat { kAscii, kBinary, kBinaryCompressed };

CloudReadResult read_ply(const std::string& path);
CloudReadResult read_pcd(const std::string& path);
void write_ply(const std::string& path, const PointCloud& cloud,
               PlyFormat format = PlyFormat::kBinaryLittleEndian);
void write_pcd(const std::string& path, const PointCloud& cloud,
               PcdFormat format = PcdFormat::kBinaryCompressed);

// The points (x y z only) of many clouds as one binary PLY, without merging them in memory.
void write_ply_points(const std::string& path, const CloudVisitor& clouds);
inline void write_ply_points(const std::string& path, const std::vector<PointCloud>& clouds) {
  write_ply_points(path, visit_each(clouds));
}

// How write_cloud encodes: ascii, binary or binary_compressed (PCD only); none: binary for PLY,
// binary_compressed for PCD.
enum class CloudEncoding { kAscii, kBinary, kBinaryCompressed };
inline std::span<const EnumName<CloudEncoding>> names_of(CloudEncoding) {
  static constexpr EnumName<CloudEncoding> kNames[] = {
      {CloudEncoding::kAscii, "ascii"},
      {CloudEncoding::kBinary, "binary"},
      {CloudEncoding::kBinaryCompressed, "binary_compressed"}};
  return kNames;
}

// By extension (.ply, .pcd).
CloudReadResult read_cloud(const std::string& path);
void write_cloud(const std::string& path, const PointCloud& cloud,
                 std::optional<CloudEncoding> encoding = std::nullopt);

// LZF as PCL's binary_compressed uses it; exposed for tests.
std::vector<unsigned char> lzf_compress(const unsigned char* in, std::size_t n);
// False if the stream is corrupt or does not decode to exactly out_n bytes.
bool lzf_decompress(const unsigned char* in, std::size_t n, unsigned char* out, std::size_t out_n);

}  // namespace gridnbv
