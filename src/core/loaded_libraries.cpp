#include "kerf/core/loaded_libraries.hpp"

#include <link.h>

#include <filesystem>
#include <utility>

namespace kerf {

namespace {

struct Query {
  std::string_view stem;
  std::vector<std::string> found;
};

int collect(dl_phdr_info* info, std::size_t, void* data) {
  auto& q = *static_cast<Query*>(data);
  if (info->dlpi_name == nullptr || info->dlpi_name[0] == '\0') return 0;  // the executable
  const std::filesystem::path path(info->dlpi_name);
  if (path.filename().string().starts_with(q.stem)) {
    std::error_code ec;
    const std::filesystem::path real = std::filesystem::canonical(path, ec);
    q.found.push_back(ec ? path.string() : real.string());
  }
  return 0;
}

}  // namespace

std::vector<std::string> loaded_libraries(std::string_view stem) {
  Query q{stem, {}};
  dl_iterate_phdr(collect, &q);
  return q.found;
}

std::vector<std::string> loaded_blas() {
  std::vector<std::string> all;
  for (const std::string_view stem : {"libblas.so", "libopenblas", "liblapack.so"})
    for (std::string& path : loaded_libraries(stem)) all.push_back(std::move(path));
  return all;
}

}  // namespace kerf
