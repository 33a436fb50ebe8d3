#include "kerf/setup/particle_input.hpp"

#include <algorithm>
#include <array>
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
  // Cells of about one diameter, ordered layer by layer: the slowest axis is the one
  // with the most cells (thinnest layers), the fastest the one with the fewest. A
  // particle's neighbours then lie within about one layer of it in id order, so the
  // id-ordered force loop touches a small window of memory (measured on the 50k bed:
  // about 5-10% faster than a Morton order, whose jumps across octants are large).
  const Vec3 len = box.length();
  double rsum = 0.0;
  for (const auto& sp : spheres) rsum += sp.radius;
  const double cell = spheres.empty() ? 1.0 : 2.4 * rsum / static_cast<double>(spheres.size());
  std::array<std::uint64_t, 3> n{};
  for (int d = 0; d < 3; ++d) n[d] = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(len[d] / cell));
  std::array<int, 3> ax{0, 1, 2};
  std::stable_sort(ax.begin(), ax.end(), [&](int a, int b) { return n[a] > n[b]; });
  std::vector<std::uint64_t> key(spheres.size());
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    std::array<std::uint64_t, 3> c{};
    for (int d = 0; d < 3; ++d) {
      const double u = std::clamp((spheres[i].x[d] - box.lo[d]) / len[d], 0.0, 1.0);
      c[d] = std::min(n[d] - 1, static_cast<std::uint64_t>(u * static_cast<double>(n[d])));
    }
    key[i] = (c[ax[0]] * n[ax[1]] + c[ax[1]]) * n[ax[2]] + c[ax[2]];
  }
  std::vector<std::size_t> order(spheres.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  for (std::size_t k = 0; k < order.size(); ++k) spheres[order[k]].gid = static_cast<std::int64_t>(k);
}

}  // namespace kerf
