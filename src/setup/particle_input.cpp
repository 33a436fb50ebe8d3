#include "kerf/setup/particle_input.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <numeric>
#include <sstream>

#include "kerf/core/error.hpp"

namespace kerf {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  return out;
}

std::uint64_t spread_bits(std::uint64_t v) {
  // Interleave the low 21 bits of v with two zero bits each (3D Morton code).
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::vector<SphereRecord> read_sphere_csv(const std::filesystem::path& file, const std::string& key_path) {
  std::ifstream in(file);
  if (!in) throw InputError(key_path, "cannot open '" + file.string() + "'");
  std::string line;
  if (!std::getline(in, line)) throw InputError(key_path, "'" + file.string() + "' is empty");
  const auto header = split(line);
  int col[4] = {-1, -1, -1, -1};
  const char* names[4] = {"x", "y", "z", "radius"};
  for (int k = 0; k < 4; ++k) {
    const auto it = std::find(header.begin(), header.end(), names[k]);
    if (it == header.end())
      throw InputError(
          key_path,
          "'" + file.string() + "' line 1: the header needs columns x, y, z, radius (got '" + line + "')");
    col[k] = static_cast<int>(it - header.begin());
  }
  int vcol[3] = {-1, -1, -1};
  const char* vnames[3] = {"vx", "vy", "vz"};
  for (int k = 0; k < 3; ++k) {
    const auto it = std::find(header.begin(), header.end(), vnames[k]);
    vcol[k] = it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
  if ((vcol[0] < 0) != (vcol[1] < 0) || (vcol[0] < 0) != (vcol[2] < 0))
    throw InputError(key_path, "'" + file.string() + "' line 1: give all of vx, vy, vz or none");
  std::vector<SphereRecord> out;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(line);
    double v[4];
    for (int k = 0; k < 4; ++k) {
      const auto c = static_cast<std::size_t>(col[k]);
      const std::string& txt = c < cells.size() ? cells[c] : std::string();
      const auto res = std::from_chars(txt.data(), txt.data() + txt.size(), v[k]);
      if (txt.empty() || res.ec != std::errc() || res.ptr != txt.data() + txt.size())
        throw InputError(key_path, "'" + file.string() + "' line " + std::to_string(line_no) + ": column " +
                                       names[k] + " is not a number ('" + txt + "')");
    }
    if (!(v[3] > 0.0))
      throw InputError(key_path, "'" + file.string() + "' line " + std::to_string(line_no) + ": radius " +
                                     cells[static_cast<std::size_t>(col[3])] + " must be > 0 [m]");
    SphereRecord rec{Vec3(v[0], v[1], v[2]), v[3], -1, Vec3::Zero(), false};
    if (vcol[0] >= 0) {
      for (int k = 0; k < 3; ++k) {
        const auto c = static_cast<std::size_t>(vcol[k]);
        const std::string& txt = c < cells.size() ? cells[c] : std::string();
        const auto res = std::from_chars(txt.data(), txt.data() + txt.size(), rec.v[k]);
        if (txt.empty() || res.ec != std::errc() || res.ptr != txt.data() + txt.size())
          throw InputError(key_path, "'" + file.string() + "' line " + std::to_string(line_no) + ": column " +
                                         vnames[k] + " is not a number ('" + txt + "')");
      }
      rec.has_velocity = true;
    }
    out.push_back(rec);
  }
  return out;
}

void assign_spatial_ids(std::vector<SphereRecord>& spheres, const Box& box) {
  const Vec3 len = box.length();
  std::vector<std::uint64_t> key(spheres.size());
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    std::uint64_t code = 0;
    for (int d = 0; d < 3; ++d) {
      double u = (spheres[i].x[d] - box.lo[d]) / len[d];
      u = std::clamp(u, 0.0, 1.0);
      code |= spread_bits(static_cast<std::uint64_t>(u * 2097151.0)) << d;
    }
    key[i] = code;
  }
  std::vector<std::size_t> order(spheres.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  for (std::size_t k = 0; k < order.size(); ++k) spheres[order[k]].gid = static_cast<std::int64_t>(k);
}

}  // namespace kerf
