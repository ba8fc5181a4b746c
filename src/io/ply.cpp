// PLY (Turk 1994): ascii, binary_little_endian and binary_big_endian read; ascii and binary
// little-endian written.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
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

}  // namespace

CloudReadResult read_ply(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  const auto file_size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open");
  std::string line;
  auto next_line = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!next_line() || line != "ply") throw Error(path, "not a PLY file (no 'ply' magic line)");
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  int header_lines = 1;
  while (next_line()) {
    if (++header_lines > 10000) throw Error(path, "PLY header too long");
    std::istringstream ls(line);
    std::string kw;
    ls >> kw;
    if (kw.empty() || kw == "comment" || kw == "obj_info") continue;
    if (kw == "end_header") {
      ended = true;
      break;
    }
    if (kw == "format") {
      ls >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        throw Error(path, "unknown PLY format '" + format + "'");
    } else if (kw == "element") {
      PlyElement e;
      std::string count;
      ls >> e.name >> count;
      if (e.name.empty() || count.empty() ||
          count.find_first_not_of("0123456789") != std::string::npos)
        throw Error(path, "bad element line '" + line + "'");
      if (count.size() > 18) throw Error(path, "element count '" + count + "' too large");
      e.count = std::stoull(count);
      elements.push_back(e);
    } else if (kw == "property") {
      if (elements.empty()) throw Error(path, "property before any element");
      PlyProperty p;
      std::string type;
      ls >> type;
      if (type == "list") {
        std::string ct, it;
        ls >> ct >> it >> p.name;
        p.is_list = true;
        if (!ply_type(ct, p.count_size, p.count_kind) || p.count_kind == 'f')
          throw Error(path, "unknown list count type '" + ct + "'");
        if (!ply_type(it, p.type_size, p.kind))
          throw Error(path, "unknown property type '" + it + "'");
      } else {
        ls >> p.name;
        if (!ply_type(type, p.type_size, p.kind))
          throw Error(path, "unknown property type '" + type + "' of property '" + p.name + "'");
      }
      if (p.name.empty()) throw Error(path, "property without a name");
      elements.back().props.push_back(p);
    } else {
      throw Error(path, "unknown header line '" + line + "'");
    }
  }
  if (!ended) throw Error(path, "truncated header (no end_header)");
  if (format.empty()) throw Error(path, "no format line");
  const bool ascii = format == "ascii", swap = format == "binary_big_endian";
  const auto vit = std::find_if(elements.begin(), elements.end(),
                                [](const PlyElement& e) { return e.name == "vertex"; });
  if (vit == elements.end()) throw Error(path, "no vertex element");
  for (const auto& p : vit->props)
    if (p.is_list) throw Error(path, "vertex property '" + p.name + "' is a list");

  const std::uint64_t remaining = file_size - static_cast<std::uint64_t>(in.tellg());
  CloudReadResult res;
  std::vector<std::string> names;
  for (const auto& p : vit->props) names.push_back(p.name);
  detail::CloudAssembler cloud(path, names, res.ignored_fields);
  std::vector<double> row(names.size());

  // Skips the elements before the vertices.
  for (auto e = elements.begin(); e != vit; ++e) {
    for (std::uint64_t i = 0; i < e->count; ++i) {
      if (ascii) {
        if (!next_line()) throw Error(path, "truncated in element '" + e->name + "'");
        continue;
      }
      for (const auto& p : e->props) {
        std::uint64_t n = 1;
        if (p.is_list) {
          unsigned char b[8];
          if (!in.read(reinterpret_cast<char*>(b), p.count_size))
            throw Error(path, "truncated in element '" + e->name + "'");
          n = static_cast<std::uint64_t>(decode(b, p.count_size, p.count_kind, swap));
        }
        if (n > file_size) throw Error(path, "truncated in element '" + e->name + "'");
        in.seekg(static_cast<std::streamoff>(n * p.type_size), std::ios::cur);
        if (!in || static_cast<std::uint64_t>(in.tellg()) > file_size)
          throw Error(path, "truncated in element '" + e->name + "'");
      }
    }
  }

  const std::uint64_t n = vit->count;
  if (ascii) {
    // Each ascii vertex takes at least two bytes per property.
    if (n > (remaining + 1) / (2 * names.size()))
      throw Error(path,
                  "header promises " + std::to_string(n) + " vertices, more than the file holds");
    cloud.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      if (!next_line())
        throw Error(path,
                    "truncated: " + std::to_string(i) + " of " + std::to_string(n) + " vertices");
      std::istringstream ls(line);
      for (std::size_t k = 0; k < names.size(); ++k) {
        std::string tok;
        if (!(ls >> tok)) throw Error(path, "vertex " + std::to_string(i) + " has too few values");
        char* end = nullptr;
        row[k] = std::strtod(tok.c_str(), &end);
        if (end == tok.c_str() || *end != '\0')
          throw Error(path, "vertex " + std::to_string(i) + ": '" + tok + "' is not a number");
      }
      cloud.add(row.data());
    }
  } else {
    std::size_t stride = 0;
    for (const auto& p : vit->props) stride += p.type_size;
    if (n > remaining / stride)
      throw Error(path, "header promises " + std::to_string(n) + " vertices of " +
                            std::to_string(stride) + " bytes, the file holds " +
                            std::to_string(remaining) + " bytes of data");
    std::vector<unsigned char> buf(n * stride);
    if (!in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size())))
      throw Error(path, "truncated vertex data");
    cloud.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      const unsigned char* p = buf.data() + i * stride;
      for (std::size_t k = 0; k < names.size(); ++k) {
        row[k] = decode(p, vit->props[k].type_size, vit->props[k].kind, swap);
        p += vit->props[k].type_size;
      }
      cloud.add(row.data());
    }
  }
  res.cloud = cloud.finish();
  return res;
}

void write_ply(const std::string& path, const PointCloud& c, PlyFormat format) {
  c.validate(path);
  const auto fields = detail::write_fields(c);
  write_file_atomic(path, [&](std::ostream& out) {
    const bool ascii = format == PlyFormat::kAscii;
    out << "ply\nformat " << (ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
        << "comment written by gridnbv\nelement vertex " << c.size() << "\n";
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

void write_ply_points(const std::string& path, const std::vector<PointCloud>& clouds) {
  std::size_t n = 0;
  for (const auto& c : clouds) {
    c.validate(path);
    n += c.count_returns();
  }
  write_file_atomic(path, [&](std::ostream& out) {
    out << "ply\nformat binary_little_endian 1.0\ncomment written by gridnbv\nelement vertex " << n
        << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (const auto& c : clouds)
      for (std::size_t i = 0; i < c.size(); ++i)
        if (c.is_return(i)) out.write(reinterpret_cast<const char*>(c.points[i].data()), 12);
  });
}

}  // namespace gridnbv
