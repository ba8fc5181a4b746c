// PCD v0.7 (PCL): DATA ascii, binary and binary_compressed (LZF, fields stored one after another).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "io/cloud_fields.hpp"

namespace gridnbv {

std::vector<unsigned char> lzf_compress(const unsigned char* in, std::size_t n) {
  std::vector<unsigned char> out;
  out.reserve(n + n / 32 + 16);
  std::vector<std::int64_t> table(1 << 16, -1);
  std::size_t ip = 0, lit = 0;
  auto flush = [&](std::size_t end) {
    while (lit < end) {
      const std::size_t run = std::min<std::size_t>(32, end - lit);
      out.push_back(static_cast<unsigned char>(run - 1));
      out.insert(out.end(), in + lit, in + lit + run);
      lit += run;
    }
  };
  while (ip + 2 < n) {
    const std::uint32_t key = (in[ip] << 16) | (in[ip + 1] << 8) | in[ip + 2];
    const std::uint32_t h = (key * 2654435761u) >> 16;
    const std::int64_t ref = table[h];
    table[h] = static_cast<std::int64_t>(ip);
    if (ref >= 0 && ip - ref <= 8192 && std::memcmp(in + ref, in + ip, 3) == 0) {
      const std::size_t max_len = std::min<std::size_t>(264, n - ip);
      std::size_t len = 3;
      while (len < max_len && in[ref + len] == in[ip + len]) ++len;
      flush(ip);
      const std::size_t off = ip - static_cast<std::size_t>(ref) - 1, l = len - 2;
      if (l < 7) {
        out.push_back(static_cast<unsigned char>((l << 5) | (off >> 8)));
      } else {
        out.push_back(static_cast<unsigned char>((7 << 5) | (off >> 8)));
        out.push_back(static_cast<unsigned char>(l - 7));
      }
      out.push_back(static_cast<unsigned char>(off & 0xff));
      ip += len;
      lit = ip;
    } else {
      ++ip;
    }
  }
  flush(n);
  return out;
}

bool lzf_decompress(const unsigned char* in, std::size_t n, unsigned char* out, std::size_t out_n) {
  std::size_t ip = 0, op = 0;
  while (ip < n) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (ip + len > n || op + len > out_n) return false;
      std::memcpy(out + op, in + ip, len);
      ip += len;
      op += len;
    } else {
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= n) return false;
        len += in[ip++];
      }
      if (ip >= n) return false;
      const std::size_t back = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
      len += 2;
      if (back > op || op + len > out_n) return false;
      for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];
    }
  }
  return op == out_n;
}

namespace {

struct PcdField {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
};

double decode(const unsigned char* p, const PcdField& f) {
  switch (f.type) {
    case 'F':
      if (f.size == 4) {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      } else {
        double v;
        std::memcpy(&v, p, 8);
        return v;
      }
    case 'I': {
      std::int64_t v = 0;
      if (f.size == 1) v = static_cast<std::int8_t>(p[0]);
      if (f.size == 2) {
        std::int16_t t;
        std::memcpy(&t, p, 2);
        v = t;
      }
      if (f.size == 4) {
        std::int32_t t;
        std::memcpy(&t, p, 4);
        v = t;
      }
      if (f.size == 8) std::memcpy(&v, p, 8);
      return static_cast<double>(v);
    }
    default: {
      std::uint64_t v = 0;
      std::memcpy(&v, p, f.size);
      return static_cast<double>(v);
    }
  }
}

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 1, points = 0;
  bool have_points = false;
  std::string data;  // ascii, binary or binary_compressed
  std::size_t stride = 0;
  std::optional<Iso3> viewpoint;
};

// A header line's count; Error naming the keyword otherwise.
std::uint64_t count_of(const std::string& path, const std::string& kw, const std::string& tok) {
  if (tok.empty() || tok.size() > 15 || tok.find_first_not_of("0123456789") != std::string::npos)
    throw Error(path, kw + ": '" + tok + "' is not a count");
  return std::stoull(tok);
}

// The header lines up to DATA, as read (sizes, types and counts per field in `h` and the vectors).
void read_header_lines(std::ifstream& in, const std::string& path, PcdHeader& h,
                       std::vector<int>& sizes, std::vector<int>& counts,
                       std::vector<char>& types) {
  std::string line;
  int header_lines = 0;
  while (h.data.empty()) {
    if (!std::getline(in, line)) throw Error(path, "truncated header (no DATA line)");
    if (++header_lines > 1000) throw Error(path, "not a PCD file (no DATA line in 1000 lines)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string kw, tok;
    ls >> kw;
    if (kw == "VERSION") continue;
    if (kw == "VIEWPOINT") {
      h.viewpoint = detail::parse_viewpoint(path, ls);
    } else if (kw == "FIELDS" || kw == "COLUMNS") {
      while (ls >> tok) h.fields.push_back({tok});
    } else if (kw == "SIZE") {
      while (ls >> tok) sizes.push_back(static_cast<int>(count_of(path, kw, tok)));
    } else if (kw == "TYPE") {
      while (ls >> tok) {
        if (tok.size() != 1 || std::string("FIU").find(tok[0]) == std::string::npos)
          throw Error(path, "unknown field type '" + tok + "' (PCD types are F, I, U)");
        types.push_back(tok[0]);
      }
    } else if (kw == "COUNT") {
      while (ls >> tok) counts.push_back(static_cast<int>(count_of(path, kw, tok)));
    } else if (kw == "WIDTH" || kw == "HEIGHT" || kw == "POINTS") {
      ls >> tok;
      (kw == "WIDTH" ? h.width : kw == "HEIGHT" ? h.height : h.points) = count_of(path, kw, tok);
      h.have_points = h.have_points || kw == "POINTS";
    } else if (kw == "DATA") {
      ls >> h.data;
      if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
        throw Error(path, "unknown DATA format '" + h.data + "'");
    } else {
      throw Error(path,
                  header_lines == 1 ? "not a PCD file" : "unknown header line '" + line + "'");
    }
  }
}

PcdHeader read_header(std::ifstream& in, const std::string& path) {
  PcdHeader h;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  read_header_lines(in, path, h, sizes, counts, types);
  if (h.fields.empty()) throw Error(path, "no FIELDS line");
  if (sizes.size() != h.fields.size()) throw Error(path, "SIZE does not give one size per field");
  if (types.size() != h.fields.size()) throw Error(path, "TYPE does not give one type per field");
  if (!counts.empty() && counts.size() != h.fields.size())
    throw Error(path, "COUNT does not give one count per field");
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    auto& f = h.fields[k];
    f.size = sizes[k];
    f.type = types[k];
    f.count = counts.empty() ? 1 : counts[k];
    const bool ok = f.type == 'F' ? (f.size == 4 || f.size == 8)
                                  : (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8);
    if (!ok)
      throw Error(path, "field '" + f.name + "' has unknown type " + std::string(1, f.type) +
                            std::to_string(f.size));
    if (f.count < 1 || f.count > 4096) throw Error(path, "field '" + f.name + "' has a bad COUNT");
    h.stride += static_cast<std::size_t>(f.size) * f.count;
  }
  if (h.height != 0 && h.width > (1ull << 40) / h.height)
    throw Error(path, "WIDTH x HEIGHT too large");
  if (h.points > (1ull << 40)) throw Error(path, "POINTS too large");
  if (!h.have_points) h.points = h.width * h.height;
  if (h.width * h.height != h.points)
    throw Error(path, "WIDTH x HEIGHT (" + std::to_string(h.width * h.height) +
                          ") differs from POINTS (" + std::to_string(h.points) + ")");
  // Keeps POINTS x row size from wrapping around: no cloud of 2^40 bytes (1 TiB) is real.
  if (h.points > (1ull << 40) / h.stride)
    throw Error(path, "POINTS (" + std::to_string(h.points) + ") x " + std::to_string(h.stride) +
                          " bytes a point is more than 2^40 bytes");
  return h;
}

// DATA ascii: a line a point; every value of a COUNT > 1 field is one column, only the first of
// each is used.
void read_ascii(std::ifstream& in, const std::string& path, const PcdHeader& h,
                std::uint64_t remaining, detail::CloudAssembler& cloud) {
  std::vector<int> col_of_field;
  std::size_t columns = 0;
  for (const auto& f : h.fields) {
    col_of_field.push_back(static_cast<int>(columns));
    columns += static_cast<std::size_t>(f.count);
  }
  if (h.points > (remaining + 1) / (2 * columns))
    throw Error(
        path, "header promises " + std::to_string(h.points) + " points, more than the file holds");
  cloud.reserve(h.points);
  std::vector<double> vals(columns), row(h.fields.size());
  std::string line;
  for (std::uint64_t i = 0; i < h.points; ++i) {
    if (!std::getline(in, line))
      throw Error(
          path, "truncated: " + std::to_string(i) + " of " + std::to_string(h.points) + " points");
    std::istringstream ls(line);
    for (std::size_t k = 0; k < columns; ++k) {
      std::string tok;
      if (!(ls >> tok)) throw Error(path, "point " + std::to_string(i) + " has too few values");
      char* end = nullptr;
      vals[k] = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || (*end != '\0' && *end != '\r'))
        throw Error(path, "point " + std::to_string(i) + ": '" + tok + "' is not a number");
    }
    for (std::size_t f = 0; f < h.fields.size(); ++f) row[f] = vals[col_of_field[f]];
    cloud.add(row.data());
  }
}

// DATA binary: the rows as stored.
std::vector<unsigned char> read_binary(std::ifstream& in, const std::string& path,
                                       const PcdHeader& h, std::uint64_t remaining) {
  if (h.points > remaining / h.stride)
    throw Error(path, "header promises " + std::to_string(h.points) + " points of " +
                          std::to_string(h.stride) + " bytes, the file holds " +
                          std::to_string(remaining) + " bytes of data");
  std::vector<unsigned char> buf(h.points * h.stride);
  if (!in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size())))
    throw Error(path, "truncated binary data");
  return buf;
}

// DATA binary_compressed: LZF of the fields stored one after another (all x, then all y, ...),
// decoded and interleaved into rows.
std::vector<unsigned char> read_compressed(std::ifstream& in, const std::string& path,
                                           const PcdHeader& h, std::uint64_t remaining) {
  std::uint32_t sizes[2];
  if (!in.read(reinterpret_cast<char*>(sizes), 8)) throw Error(path, "truncated compressed header");
  const std::uint64_t csize = sizes[0], usize = sizes[1];
  if (usize != h.points * h.stride)
    throw Error(path, "compressed data decodes to " + std::to_string(usize) + " bytes, " +
                          std::to_string(h.points) + " points need " +
                          std::to_string(h.points * h.stride));
  if (csize > remaining - 8)
    throw Error(path, "compressed size " + std::to_string(csize) + " exceeds the file");
  // LZF expands at most ~100x; anything claiming more is corrupt, not a reason to allocate.
  if (usize > csize * 128 + 1024) throw Error(path, "implausible compression ratio (corrupt file)");
  std::vector<unsigned char> comp(csize);
  if (!in.read(reinterpret_cast<char*>(comp.data()), static_cast<std::streamsize>(csize)))
    throw Error(path, "truncated compressed data");
  std::vector<unsigned char> soa(usize);
  if (usize > 0 && !lzf_decompress(comp.data(), csize, soa.data(), usize))
    throw Error(path, "corrupt LZF data");
  std::vector<unsigned char> buf(usize);
  std::size_t soa_off = 0, row_off = 0;
  for (const auto& f : h.fields) {
    const std::size_t fs = static_cast<std::size_t>(f.size) * f.count;
    for (std::uint64_t i = 0; i < h.points; ++i)
      std::memcpy(buf.data() + i * h.stride + row_off, soa.data() + soa_off + i * fs, fs);
    soa_off += fs * h.points;
    row_off += fs;
  }
  return buf;
}

void add_rows(const std::vector<unsigned char>& buf, const PcdHeader& h,
              detail::CloudAssembler& cloud) {
  cloud.reserve(h.points);
  std::vector<double> row(h.fields.size());
  for (std::uint64_t i = 0; i < h.points; ++i) {
    const unsigned char* p = buf.data() + i * h.stride;
    for (std::size_t f = 0; f < h.fields.size(); ++f) {
      row[f] = decode(p, h.fields[f]);
      p += static_cast<std::size_t>(h.fields[f].size) * h.fields[f].count;
    }
    cloud.add(row.data());
  }
}

}  // namespace

CloudReadResult read_pcd(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  const auto file_size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open");
  const PcdHeader h = read_header(in, path);
  CloudReadResult res;
  std::vector<std::string> used_names;
  for (const auto& f : h.fields) used_names.push_back(f.name);
  detail::CloudAssembler cloud(path, used_names, res.ignored_fields);
  const std::uint64_t remaining = file_size - static_cast<std::uint64_t>(in.tellg());
  if (h.data == "ascii")
    read_ascii(in, path, h, remaining, cloud);
  else
    add_rows(h.data == "binary" ? read_binary(in, path, h, remaining)
                                : read_compressed(in, path, h, remaining),
             h, cloud);
  res.nan_points = cloud.nan_points();
  res.viewpoint = h.viewpoint;
  res.cloud = cloud.finish();
  return res;
}

void write_pcd(const std::string& path, const PointCloud& c, PcdFormat format,
               const Iso3& viewpoint) {
  c.validate(path, true);
  const auto fields = detail::write_fields(c);
  write_file_atomic(path, [&](std::ostream& out) {
    out << "# .PCD v0.7 - Point Cloud Data file format (written by gridnbv)\nVERSION 0.7\nFIELDS";
    for (const auto& f : fields) out << ' ' << f.name;
    out << "\nSIZE";
    for (const auto& f : fields) out << ' ' << f.size;
    out << "\nTYPE";
    for (const auto& f : fields) out << ' ' << f.pcd_type;
    out << "\nCOUNT";
    for (std::size_t k = 0; k < fields.size(); ++k) out << " 1";
    out << "\nWIDTH " << c.size() << "\nHEIGHT 1\nVIEWPOINT " << detail::format_viewpoint(viewpoint)
        << "\nPOINTS " << c.size() << "\nDATA "
        << (format == PcdFormat::kAscii    ? "ascii"
            : format == PcdFormat::kBinary ? "binary"
                                           : "binary_compressed")
        << "\n";
    if (format == PcdFormat::kAscii) {
      out.precision(9);
      for (std::size_t i = 0; i < c.size(); ++i) {
        out << c.points[i].x() << ' ' << c.points[i].y() << ' ' << c.points[i].z();
        if (c.has_line()) out << ' ' << c.line[i];
        if (c.has_beam()) out << ' ' << c.beam[i];
        if (c.has_range()) out << ' ' << c.range_m[i];
        if (c.has_returned()) out << ' ' << static_cast<int>(c.returned[i]);
        if (c.has_intensity()) out << ' ' << c.intensity[i];
        out << '\n';
      }
      return;
    }
    std::size_t stride = 0;
    for (const auto& f : fields) stride += f.size;
    std::vector<unsigned char> rows(c.size() * stride);
    for (std::size_t i = 0; i < c.size(); ++i) detail::pack_point(c, i, rows.data() + i * stride);
    if (format == PcdFormat::kBinary) {
      out.write(reinterpret_cast<const char*>(rows.data()),
                static_cast<std::streamsize>(rows.size()));
      return;
    }
    std::vector<unsigned char> soa(rows.size());
    std::size_t soa_off = 0, row_off = 0;
    for (const auto& f : fields) {
      for (std::size_t i = 0; i < c.size(); ++i)
        std::memcpy(soa.data() + soa_off + i * f.size, rows.data() + i * stride + row_off, f.size);
      soa_off += static_cast<std::size_t>(f.size) * c.size();
      row_off += f.size;
    }
    const auto comp = lzf_compress(soa.data(), soa.size());
    const std::uint32_t sz[2] = {static_cast<std::uint32_t>(comp.size()),
                                 static_cast<std::uint32_t>(soa.size())};
    out.write(reinterpret_cast<const char*>(sz), 8);
    out.write(reinterpret_cast<const char*>(comp.data()),
              static_cast<std::streamsize>(comp.size()));
  });
}

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

// The cloud as written: no-returns kept, set to NaN or left out.
PointCloud with_no_returns(const PointCloud& c, NoReturns mode) {
  PointCloud out;
  if (mode == NoReturns::kNan) {
    out = c;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i < c.size(); ++i)
      if (!c.is_return(i)) out.points[i] = Vec3f(nan, nan, nan);
    return out;
  }
  return c.select([&](std::size_t i) { return c.is_return(i); });
}

}  // namespace

CloudReadResult read_cloud(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".ply") return read_ply(path);
  if (ext == ".pcd") return read_pcd(path);
  if (ext == ".3d") return read_3dtk(path);
  if (ext == ".csv") return read_pointmatcher_csv(path);
  throw Error(path, "unknown point cloud format (gridnbv reads .ply, .pcd, .3d and .csv)");
}

void write_cloud(const std::string& path, const PointCloud& c, const CloudWriteOptions& o) {
  const std::string ext = lower_extension(path);
  using E = CloudEncoding;
  if (ext != ".ply" && ext != ".pcd")
    throw Error(path, "unknown point cloud format to write (use .ply or .pcd)");
  if (ext == ".ply" && o.encoding == E::kBinaryCompressed)
    throw Error(path, "PLY format must be ascii or binary, got 'binary_compressed'");
  c.validate(path);
  if (o.viewpoint && !o.viewpoint->matrix().allFinite())
    throw Error(path, "the viewpoint to write is not finite");
  const bool keep = o.no_returns == NoReturns::kFlag || c.count_returns() == c.size();
  const PointCloud converted = keep ? PointCloud{} : with_no_returns(c, o.no_returns);
  const PointCloud& w = keep ? c : converted;
  if (ext == ".ply")
    return write_ply(path, w,
                     o.encoding == E::kAscii ? PlyFormat::kAscii : PlyFormat::kBinaryLittleEndian,
                     o.viewpoint.value_or(Iso3::Identity()));
  const PcdFormat f = o.encoding == E::kAscii    ? PcdFormat::kAscii
                      : o.encoding == E::kBinary ? PcdFormat::kBinary
                                                 : PcdFormat::kBinaryCompressed;
  write_pcd(path, w, f, o.viewpoint.value_or(Iso3::Identity()));
}

}  // namespace gridnbv
