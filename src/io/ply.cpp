// PLY (Turk 1994): ascii, binary_little_endian and binary_big_endian read; ascii and binary
// little-endian written.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "io/cloud_fields.hpp"

namespace gridnbv {

static_assert(std::endian::native == std::endian::little,
              "gridnbv's binary I/O assumes little-endian");

namespace {

struct PlyProperty {
  std::string name;
  int type_size = 0;  // bytes of the value (or of list items)
  char kind = 'f';    // 'f' float, 'i' signed, 'u' unsigned
  bool is_list = false;
  int count_size = 0;
  char count_kind = 'u';
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
};

bool ply_type(const std::string& t, int& size, char& kind) {
  static const std::pair<const char*, std::pair<int, char>> types[] = {
      {"char", {1, 'i'}},  {"int8", {1, 'i'}},    {"uchar", {1, 'u'}},  {"uint8", {1, 'u'}},
      {"short", {2, 'i'}}, {"int16", {2, 'i'}},   {"ushort", {2, 'u'}}, {"uint16", {2, 'u'}},
      {"int", {4, 'i'}},   {"int32", {4, 'i'}},   {"uint", {4, 'u'}},   {"uint32", {4, 'u'}},
      {"float", {4, 'f'}}, {"float32", {4, 'f'}}, {"double", {8, 'f'}}, {"float64", {8, 'f'}}};
  for (const auto& [n, sk] : types)
    if (t == n) {
      size = sk.first;
      kind = sk.second;
      return true;
    }
  return false;
}

double decode(const unsigned char* p, int size, char kind, bool swap) {
  unsigned char b[8];
  std::memcpy(b, p, size);
  if (swap) std::reverse(b, b + size);
  switch (size) {
    case 1:
      return kind == 'i' ? static_cast<double>(static_cast<std::int8_t>(b[0])) : b[0];
    case 2: {
      std::uint16_t u;
      std::memcpy(&u, b, 2);
      return kind == 'i' ? static_cast<double>(static_cast<std::int16_t>(u)) : u;
    }
    case 4: {
      if (kind == 'f') {
        float f;
        std::memcpy(&f, b, 4);
        return f;
      }
      std::uint32_t u;
      std::memcpy(&u, b, 4);
      return kind == 'i' ? static_cast<double>(static_cast<std::int32_t>(u)) : u;
    }
    default: {
      double d;
      std::memcpy(&d, b, 8);
      return d;
    }
  }
}

// The file being read, a line at a time in the header and in ascii data.
struct PlyInput {
  explicit PlyInput(const std::string& p) : path(p), in(p, std::ios::binary) {
    std::error_code ec;
    file_size = std::filesystem::file_size(p, ec);
  }
  std::string path;
  std::ifstream in;
  std::uint64_t file_size = 0;
  std::string line;
  bool next_line() {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
};

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  std::optional<Iso3> viewpoint;
};

PlyElement element_line(const PlyInput& f, std::istringstream& ls) {
  PlyElement e;
  std::string count;
  ls >> e.name >> count;
  if (e.name.empty() || count.empty() || count.find_first_not_of("0123456789") != std::string::npos)
    throw Error(f.path, "bad element line '" + f.line + "'");
  if (count.size() > 18) throw Error(f.path, "element count '" + count + "' too large");
  e.count = std::stoull(count);
  return e;
}

PlyProperty property_line(const PlyInput& f, std::istringstream& ls) {
  PlyProperty p;
  std::string type;
  ls >> type;
  if (type == "list") {
    std::string ct, it;
    ls >> ct >> it >> p.name;
    p.is_list = true;
    if (!ply_type(ct, p.count_size, p.count_kind) || p.count_kind == 'f')
      throw Error(f.path, "unknown list count type '" + ct + "'");
    if (!ply_type(it, p.type_size, p.kind))
      throw Error(f.path, "unknown property type '" + it + "'");
  } else {
    ls >> p.name;
    if (!ply_type(type, p.type_size, p.kind))
      throw Error(f.path, "unknown property type '" + type + "' of property '" + p.name + "'");
  }
  if (p.name.empty()) throw Error(f.path, "property without a name");
  return p;
}

PlyHeader read_header(PlyInput& f) {
  if (!f.next_line() || f.line != "ply")
    throw Error(f.path, "not a PLY file (no 'ply' magic line)");
  PlyHeader h;
  bool ended = false;
  int header_lines = 1;
  while (!ended && f.next_line()) {
    if (++header_lines > 10000) throw Error(f.path, "PLY header too long");
    std::istringstream ls(f.line);
    std::string kw;
    ls >> kw;
    if (kw == "comment") {
      // gridnbv's "comment viewpoint tx ty tz qw qx qy qz"; other comments are comments.
      std::istringstream words(f.line);
      const std::vector<std::string> w{std::istream_iterator<std::string>(words), {}};
      if (w.size() == 9 && w[1] == "viewpoint") {
        std::string skip;
        ls >> skip;
        h.viewpoint = detail::parse_viewpoint(f.path, ls);
      }
      continue;
    }
    if (kw.empty() || kw == "obj_info") continue;
    if (kw == "end_header") {
      ended = true;
    } else if (kw == "format") {
      ls >> h.format;
      if (h.format != "ascii" && h.format != "binary_little_endian" &&
          h.format != "binary_big_endian")
        throw Error(f.path, "unknown PLY format '" + h.format + "'");
    } else if (kw == "element") {
      h.elements.push_back(element_line(f, ls));
    } else if (kw == "property") {
      if (h.elements.empty()) throw Error(f.path, "property before any element");
      h.elements.back().props.push_back(property_line(f, ls));
    } else {
      throw Error(f.path, "unknown header line '" + f.line + "'");
    }
  }
  if (!ended) throw Error(f.path, "truncated header (no end_header)");
  if (h.format.empty()) throw Error(f.path, "no format line");
  return h;
}

// Skips an element before the vertices.
void skip_element(PlyInput& f, const PlyElement& e, bool ascii, bool swap) {
  const std::string truncated = "truncated in element '" + e.name + "'";
  // The least an item takes (an ascii line, or its fixed values and list counts) bounds the count
  // by the file size before any loop runs; an item of no properties takes no bytes.
  std::uint64_t min_bytes = ascii ? 1 : 0;
  if (!ascii)
    for (const auto& p : e.props) min_bytes += p.is_list ? p.count_size : p.type_size;
  if (min_bytes == 0) return;
  const std::uint64_t left = f.file_size - static_cast<std::uint64_t>(f.in.tellg());
  if (e.count > left / min_bytes)
    throw Error(f.path, "element '" + e.name + "' promises " + std::to_string(e.count) +
                            " items, more than the file holds");
  for (std::uint64_t i = 0; i < e.count; ++i) {
    if (ascii) {
      if (!f.next_line()) throw Error(f.path, truncated);
      continue;
    }
    for (const auto& p : e.props) {
      std::uint64_t n = 1;
      if (p.is_list) {
        unsigned char b[8];
        if (!f.in.read(reinterpret_cast<char*>(b), p.count_size)) throw Error(f.path, truncated);
        const double count = decode(b, p.count_size, p.count_kind, swap);
        if (count < 0)
          throw Error(f.path,
                      "element '" + e.name + "': list '" + p.name + "' has a negative count");
        n = static_cast<std::uint64_t>(count);
      }
      if (n > f.file_size) throw Error(f.path, truncated);
      f.in.seekg(static_cast<std::streamoff>(n * p.type_size), std::ios::cur);
      if (!f.in || static_cast<std::uint64_t>(f.in.tellg()) > f.file_size)
        throw Error(f.path, truncated);
    }
  }
}

void read_ascii_vertices(PlyInput& f, const PlyElement& v, std::uint64_t remaining,
                         detail::CloudAssembler& cloud) {
  const std::uint64_t n = v.count;
  const std::size_t k_max = v.props.size();
  // Each ascii vertex takes at least two bytes per property.
  if (n > (remaining + 1) / (2 * k_max))
    throw Error(f.path,
                "header promises " + std::to_string(n) + " vertices, more than the file holds");
  cloud.reserve(n);
  std::vector<double> row(k_max);
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!f.next_line())
      throw Error(f.path,
                  "truncated: " + std::to_string(i) + " of " + std::to_string(n) + " vertices");
    std::istringstream ls(f.line);
    for (std::size_t k = 0; k < k_max; ++k) {
      std::string tok;
      if (!(ls >> tok)) throw Error(f.path, "vertex " + std::to_string(i) + " has too few values");
      char* end = nullptr;
      row[k] = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0')
        throw Error(f.path, "vertex " + std::to_string(i) + ": '" + tok + "' is not a number");
    }
    cloud.add(row.data());
  }
}

void read_binary_vertices(PlyInput& f, const PlyElement& v, std::uint64_t remaining, bool swap,
                          detail::CloudAssembler& cloud) {
  const std::uint64_t n = v.count;
  std::size_t stride = 0;
  for (const auto& p : v.props) stride += p.type_size;
  if (n > remaining / stride)
    throw Error(f.path, "header promises " + std::to_string(n) + " vertices of " +
                            std::to_string(stride) + " bytes, the file holds " +
                            std::to_string(remaining) + " bytes of data");
  std::vector<unsigned char> buf(n * stride);
  if (!f.in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size())))
    throw Error(f.path, "truncated vertex data");
  cloud.reserve(n);
  std::vector<double> row(v.props.size());
  for (std::uint64_t i = 0; i < n; ++i) {
    const unsigned char* p = buf.data() + i * stride;
    for (std::size_t k = 0; k < v.props.size(); ++k) {
      row[k] = decode(p, v.props[k].type_size, v.props[k].kind, swap);
      p += v.props[k].type_size;
    }
    cloud.add(row.data());
  }
}

}  // namespace

CloudReadResult read_ply(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  PlyInput f(path);
  if (!f.in) throw Error(path, "cannot open");
  const PlyHeader h = read_header(f);
  const bool ascii = h.format == "ascii", swap = h.format == "binary_big_endian";
  const auto vit = std::find_if(h.elements.begin(), h.elements.end(),
                                [](const PlyElement& e) { return e.name == "vertex"; });
  if (vit == h.elements.end()) throw Error(path, "no vertex element");
  for (const auto& p : vit->props)
    if (p.is_list) throw Error(path, "vertex property '" + p.name + "' is a list");
  const std::uint64_t remaining = f.file_size - static_cast<std::uint64_t>(f.in.tellg());
  CloudReadResult res;
  std::vector<std::string> names;
  for (const auto& p : vit->props) names.push_back(p.name);
  detail::CloudAssembler cloud(path, names, res.ignored_fields);
  for (auto e = h.elements.begin(); e != vit; ++e) skip_element(f, *e, ascii, swap);
  if (ascii)
    read_ascii_vertices(f, *vit, remaining, cloud);
  else
    read_binary_vertices(f, *vit, remaining, swap, cloud);
  res.nan_points = cloud.nan_points();
  res.viewpoint = h.viewpoint;
  res.cloud = cloud.finish();
  return res;
}

void write_ply(const std::string& path, const PointCloud& c, PlyFormat format,
               const Iso3& viewpoint) {
  c.validate(path, true);
  const auto fields = detail::write_fields(c);
  write_file_atomic(path, [&](std::ostream& out) {
    const bool ascii = format == PlyFormat::kAscii;
    out << "ply\nformat " << (ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
        << "comment written by gridnbv\ncomment viewpoint " << detail::format_viewpoint(viewpoint)
        << "\nelement vertex " << c.size() << "\n";
    for (const auto& f : fields) {
      const char* type = f.pcd_type == 'F' ? "float" : f.size == 2 ? "ushort" : "uchar";
      out << "property " << type << " " << f.name << "\n";
    }
    out << "end_header\n";
    if (ascii) {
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
    } else {
      std::vector<unsigned char> buf;
      unsigned char row[32];
      buf.reserve(c.size() * 32);
      for (std::size_t i = 0; i < c.size(); ++i) {
        const std::size_t k = detail::pack_point(c, i, row);
        buf.insert(buf.end(), row, row + k);
      }
      out.write(reinterpret_cast<const char*>(buf.data()),
                static_cast<std::streamsize>(buf.size()));
    }
  });
}

void write_ply_points(const std::string& path, const CloudVisitor& clouds) {
  std::size_t n = 0;
  clouds([&](const PointCloud& c) {
    c.validate(path);
    n += c.count_returns();
  });
  write_file_atomic(path, [&](std::ostream& out) {
    out << "ply\nformat binary_little_endian 1.0\ncomment written by gridnbv\nelement vertex " << n
        << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    std::size_t written = 0;
    clouds([&](const PointCloud& c) {
      for (std::size_t i = 0; i < c.size(); ++i)
        if (c.is_return(i) && written < n) {
          out.write(reinterpret_cast<const char*>(c.points[i].data()), 12);
          ++written;
        }
    });
    if (written != n) throw Error(path, "the clouds changed while being written");
  });
}

}  // namespace gridnbv
