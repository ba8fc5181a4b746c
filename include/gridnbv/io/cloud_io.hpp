#pragma once
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

// Point cloud files (docs/point-cloud-io.md). Fields read and written: x y z, line, beam, range,
// returned, intensity (also read as scalar_intensity or intensities). Other fields (normals,
// colours, ...) are skipped and named in `ignored_fields`. A point whose x, y and z are all NaN
// (PCL's invalid point, no-returns of an organised cloud) is left out and counted. Every
// malformed input throws Error naming the file: missing, truncated, a header promising more data
// than the file holds, a point with some coordinates NaN or infinite, an unknown field type, bad
// compression.
struct CloudReadResult {
  PointCloud cloud;
  std::vector<std::string> ignored_fields;
  std::size_t nan_points = 0;  // all-NaN points left out
  // The sensor's pose in the cloud's frame, where the file records one: PCD VIEWPOINT, a PLY
  // "comment viewpoint tx ty tz qw qx qy qz" line (the same seven numbers).
  std::optional<Iso3> viewpoint;
  // The cloud's pose in the world (T_world_cloud), where the format keeps one beside the points:
  // 3DTK's scanNNN.frames (its last, registered pose) or else scanNNN.pose; `pose_source` names
  // the file.
  std::optional<Iso3> pose;
  std::string pose_source;
};

enum class PlyFormat { kAscii, kBinaryLittleEndian };
enum class PcdFormat { kAscii, kBinary, kBinaryCompressed };

CloudReadResult read_ply(const std::string& path);
CloudReadResult read_pcd(const std::string& path);
void write_ply(const std::string& path, const PointCloud& cloud,
               PlyFormat format = PlyFormat::kBinaryLittleEndian,
               const Iso3& viewpoint = Iso3::Identity());
void write_pcd(const std::string& path, const PointCloud& cloud,
               PcdFormat format = PcdFormat::kBinaryCompressed,
               const Iso3& viewpoint = Iso3::Identity());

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

// How no-returns (returned = 0) are written: flag (a point at max range along the beam, with
// the returned field, lossless for gridnbv), nan (x y z NaN, fields kept: PCL's and ROS's
// invalid point) or drop (left out).
enum class NoReturns { kFlag, kNan, kDrop };
inline std::span<const EnumName<NoReturns>> names_of(NoReturns) {
  static constexpr EnumName<NoReturns> kNames[] = {
      {NoReturns::kFlag, "flag"}, {NoReturns::kNan, "nan"}, {NoReturns::kDrop, "drop"}};
  return kNames;
}

struct CloudWriteOptions {
  std::optional<CloudEncoding> encoding;  // none: binary for PLY, binary_compressed for PCD
  NoReturns no_returns = NoReturns::kFlag;
  std::optional<Iso3> viewpoint;  // the sensor's pose in the cloud's frame; none: identity
};

// 3DTK's uos scans (scanNNN.3d: "x y z [reflectance]" in cm, left-handed, y up, z forward),
// converted to metres in gridnbv's frame (x forward, y left, z up), with the pose from
// scanNNN.frames or scanNNN.pose beside it where present.
CloudReadResult read_3dtk(const std::string& path);
// libpointmatcher's CSV clouds: a header naming the columns (x, y, z, others ignored) and
// comma-separated rows, or whitespace-separated x y z rows without a header.
CloudReadResult read_pointmatcher_csv(const std::string& path);

// By extension: .ply, .pcd, .3d, .csv.
CloudReadResult read_cloud(const std::string& path);
// By extension: .ply, .pcd.
void write_cloud(const std::string& path, const PointCloud& cloud, const CloudWriteOptions& o);
inline void write_cloud(const std::string& path, const PointCloud& cloud,
                        std::optional<CloudEncoding> encoding = std::nullopt) {
  write_cloud(path, cloud, CloudWriteOptions{encoding, NoReturns::kFlag, std::nullopt});
}

// LZF as PCL's binary_compressed uses it; exposed for tests.
std::vector<unsigned char> lzf_compress(const unsigned char* in, std::size_t n);
// False if the stream is corrupt or does not decode to exactly out_n bytes.
bool lzf_decompress(const unsigned char* in, std::size_t n, unsigned char* out, std::size_t out_n);

}  // namespace gridnbv
