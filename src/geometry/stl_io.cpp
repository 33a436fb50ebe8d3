#include "kerf/geometry/stl_io.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "kerf/core/error.hpp"

namespace kerf {

namespace {

constexpr std::size_t kBinaryHeader = 84;  // 80 bytes of text, then the facet count
constexpr std::size_t kBinaryFacet = 50;   // normal, 3 corners (12 floats), 2 attribute bytes

std::string bytes_text(std::uintmax_t n) { return std::to_string(n) + " bytes"; }

/// Whitespace-separated words with the line each is on.
class Words {
 public:
  explicit Words(const std::string& text) : in_(text) {}
  bool next(std::string& word) {
    while (true) {
      if (ls_ >> word) return true;
      std::string line;
      if (!std::getline(in_, line)) return false;
      ++line_no_;
      ls_.clear();
      ls_.str(line);
    }
  }
  void skip_line() {
    std::string rest;
    std::getline(ls_, rest);
  }
  int line() const { return line_no_; }

 private:
  std::istringstream in_;
  std::istringstream ls_;
  int line_no_ = 0;
};

void read_ascii(const std::string& text, const std::string& where, std::vector<Vec3>& corners,
                std::vector<Vec3>& normals) {
  Words w(text);
  std::string word;
  auto fail = [&](const std::string& what) {
    throw Error(where + ": line " + std::to_string(w.line()) + ": " + what);
  };
  auto expect = [&](const char* token) {
    if (!w.next(word)) fail(std::string("the file ends where '") + token + "' was expected");
    if (word != token) fail(std::string("expected '") + token + "', got '" + word + "'");
  };
  auto number = [&]() {
    if (!w.next(word)) fail("the file ends where a number was expected");
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0') fail("expected a number, got '" + word + "'");
    return v;
  };
  auto triple = [&]() {
    const double x = number(), y = number(), z = number();
    return Vec3(x, y, z);
  };
  expect("solid");
  w.skip_line();  // the solid's name
  while (w.next(word)) {
    if (word == "endsolid") {
      w.skip_line();
      // Several solids may follow one another.
      if (!w.next(word)) break;
      if (word != "solid") fail("expected 'solid' or the end of the file, got '" + word + "'");
      w.skip_line();
      continue;
    }
    if (word != "facet") fail("expected 'facet' or 'endsolid', got '" + word + "'");
    expect("normal");
    normals.push_back(triple());
    expect("outer");
    expect("loop");
    for (int k = 0; k < 3; ++k) {
      expect("vertex");
      corners.push_back(triple());
    }
    expect("endloop");
    expect("endfacet");
  }
}

void read_binary(const std::string& bytes, std::vector<Vec3>& corners, std::vector<Vec3>& normals) {
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, sizeof n);
  corners.reserve(3 * static_cast<std::size_t>(n));
  for (std::size_t f = 0; f < n; ++f) {
    float v[12];
    std::memcpy(v, bytes.data() + kBinaryHeader + f * kBinaryFacet, sizeof v);
    normals.emplace_back(v[0], v[1], v[2]);
    for (int k = 1; k <= 3; ++k) corners.emplace_back(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
  }
}

}  // namespace

void weld_vertices(std::vector<Vec3>& vertices, std::vector<std::array<int, 3>>& triangles) {
  std::map<std::array<double, 3>, int> index;
  std::vector<Vec3> unique;
  std::vector<int> renumber(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::array<double, 3> key{vertices[i].x(), vertices[i].y(), vertices[i].z()};
    const auto [it, fresh] = index.emplace(key, static_cast<int>(unique.size()));
    if (fresh) unique.push_back(vertices[i]);
    renumber[i] = it->second;
  }
  for (auto& t : triangles)
    for (int& v : t) v = renumber[static_cast<std::size_t>(v)];
  vertices = std::move(unique);
}

StlData read_stl(const std::filesystem::path& file) {
  const std::string where = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error("STL file not found: " + where);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot open the STL file " + where);
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string bytes = buf.str();
  StlData out;
  std::vector<Vec3> corners;
  // A binary file has exactly the size its facet count says; an ASCII one starts with
  // "solid" (some binary files do too, so the size decides first).
  bool binary = false;
  if (bytes.size() >= kBinaryHeader) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, sizeof n);
    binary = bytes.size() == kBinaryHeader + kBinaryFacet * static_cast<std::size_t>(n);
  }
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  const bool ascii = !binary && start != std::string::npos && bytes.compare(start, 5, "solid") == 0;
  if (binary) {
    read_binary(bytes, corners, out.normals);
  } else if (ascii) {
    read_ascii(bytes, where, corners, out.normals);
  } else if (bytes.size() >= kBinaryHeader) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, sizeof n);
    throw Error(where +
                ": not an STL file: it does not start with 'solid' (ASCII), and as binary its header "
                "announces " +
                std::to_string(n) + " triangles (" +
                bytes_text(kBinaryHeader + kBinaryFacet * static_cast<std::size_t>(n)) + ") but it has " +
                bytes_text(bytes.size()));
  } else {
    throw Error(where + ": not an STL file: " + bytes_text(bytes.size()) +
                ", shorter than a binary header and not starting with 'solid'");
  }
  if (corners.empty()) throw Error(where + ": the STL file has no triangles");
  out.binary = binary;
  out.corners = corners.size();
  out.triangles.resize(corners.size() / 3);
  for (std::size_t t = 0; t < out.triangles.size(); ++t)
    out.triangles[t] = {static_cast<int>(3 * t), static_cast<int>(3 * t + 1), static_cast<int>(3 * t + 2)};
  out.vertices = std::move(corners);
  weld_vertices(out.vertices, out.triangles);
  return out;
}

void write_stl(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
               const std::vector<std::array<int, 3>>& triangles, bool binary, const std::string& name) {
  auto corner = [&](const std::array<int, 3>& t, int k) -> const Vec3& {
    return vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
  };
  auto normal_of = [&](const std::array<int, 3>& t) {
    const Vec3 n = (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0));
    return n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero();
  };
  std::ofstream out(file, std::ios::binary);
  if (!out) throw Error("cannot write the STL file " + file.string());
  if (binary) {
    char header[80] = {};
    std::snprintf(header, sizeof header, "binary STL written by kerf: %s", name.c_str());
    out.write(header, sizeof header);
    const auto n = static_cast<std::uint32_t>(triangles.size());
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    for (const auto& t : triangles) {
      float v[12];
      const Vec3 nrm = normal_of(t);
      for (int d = 0; d < 3; ++d) v[d] = static_cast<float>(nrm[d]);
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) v[3 * (k + 1) + d] = static_cast<float>(corner(t, k)[d]);
      out.write(reinterpret_cast<const char*>(v), sizeof v);
      const std::uint16_t attribute = 0;
      out.write(reinterpret_cast<const char*>(&attribute), sizeof attribute);
    }
  } else {
    char line[256];
    out << "solid " << name << "\n";
    for (const auto& t : triangles) {
      const Vec3 nrm = normal_of(t);
      std::snprintf(line, sizeof line, "  facet normal %.17g %.17g %.17g\n    outer loop\n", nrm.x(), nrm.y(),
                    nrm.z());
      out << line;
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = corner(t, k);
        std::snprintf(line, sizeof line, "      vertex %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
        out << line;
      }
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << name << "\n";
  }
  if (!out) throw Error("writing the STL file " + file.string() + " failed");
}

}  // namespace kerf
