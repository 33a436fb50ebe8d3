#include "kerf/core/log.hpp"

#include <cstdio>

namespace kerf::log {
namespace {
int g_rank = 0;
bool g_quiet = false;
}  // namespace

void set_rank(int r) { g_rank = r; }
int rank() { return g_rank; }
void set_quiet(bool quiet) { g_quiet = quiet; }

void info(const std::string& line) {
  if (g_rank != 0 || g_quiet) return;
  std::fprintf(stdout, "%s\n", line.c_str());
  std::fflush(stdout);
}

void warn(const std::string& line) {
  std::fprintf(stderr, "kerf: warning (rank %d): %s\n", g_rank, line.c_str());
  std::fflush(stderr);
}

void error(const std::string& line) {
  std::fprintf(stderr, "kerf: error (rank %d): %s\n", g_rank, line.c_str());
  std::fflush(stderr);
}

}  // namespace kerf::log
