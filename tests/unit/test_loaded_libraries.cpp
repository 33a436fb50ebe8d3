#include "kerf/core/loaded_libraries.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace kerf {
namespace {

TEST(LoadedLibraries, FindsTheCLibraryByItsStemAsAnExistingFile) {
  const std::vector<std::string> libc = loaded_libraries("libc.so");
  ASSERT_EQ(libc.size(), 1u);
  EXPECT_TRUE(std::filesystem::is_regular_file(libc.front())) << libc.front();
  EXPECT_EQ(std::filesystem::path(libc.front()).filename().string().rfind("libc.so", 0), 0u);
}

TEST(LoadedLibraries, AStemNoLoadedFileBeginsWithFindsNothing) {
  EXPECT_TRUE(loaded_libraries("libkerf_no_such_library").empty());
  // A stem matches the start of a file name only, not a part inside it.
  EXPECT_TRUE(loaded_libraries("c.so").empty());
}

}  // namespace
}  // namespace kerf
