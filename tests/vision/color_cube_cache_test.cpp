// The colour cube's cache folder (vision/color_cube_cache.cpp): a mapped cube equals the
// built one on every colour; a damaged, truncated or foreign file is rebuilt, never used;
// the key follows the table; the folder follows the environment.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/support/source_paths.hpp"
#include "vision/color_cube.hpp"

namespace spotkick::vision {
namespace {

namespace fs = std::filesystem;

ColorSpec spec_named(const char* name) {
  return load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/" + name);
}

/// Colours whose index differs between A and B (all 2^24).
long differing(const ColorCube& a, const ColorCube& b) {
  long n = 0;
  for (int r = 0; r < 256; ++r)
    for (int g = 0; g < 256; ++g)
      for (int b2 = 0; b2 < 256; ++b2) n += a.index(r, g, b2) != b.index(r, g, b2);
  return n;
}

class ColorCubeCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("spotkick_cube_cache_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// The one cache file in the folder.
  fs::path file() const {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir_)) files.push_back(e.path());
    EXPECT_EQ(files.size(), 1u);
    return files.empty() ? fs::path() : files[0];
  }
  fs::path dir_;
};

TEST_F(ColorCubeCache, SecondProcessMapsTheSameCube) {
  const ColorTable table(spec_named("default.yaml"));
  const ColorCube built(table);
  const auto first = ColorCube::cached(table, dir_.string());
  EXPECT_FALSE(first->from_cache());
  EXPECT_EQ(file().filename().string(), "colorcube-" + ColorCube::cache_key(table) + ".bin");
  const auto second = ColorCube::cached(table, dir_.string());
  ASSERT_TRUE(second->from_cache());
  EXPECT_EQ(second->palette(), built.palette());
  EXPECT_EQ(differing(*second, built), 0);
}

TEST_F(ColorCubeCache, DamagedOrTruncatedFilesAreRebuiltNotUsed) {
  const ColorTable table(spec_named("default.yaml"));
  const ColorCube built(table);
  ColorCube::cached(table, dir_.string());
  const fs::path path = file();
  const auto size = fs::file_size(path);
  {  // one index past the palette, at the last colour
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size - 1));
    f.put(static_cast<char>(255));
  }
  const auto after_damage = ColorCube::cached(table, dir_.string());
  EXPECT_FALSE(after_damage->from_cache());
  EXPECT_EQ(differing(*after_damage, built), 0);
  EXPECT_TRUE(ColorCube::cached(table, dir_.string())->from_cache());  // rewritten whole

  fs::resize_file(path, size - 7);
  EXPECT_FALSE(ColorCube::cached(table, dir_.string())->from_cache());
  ASSERT_EQ(fs::file_size(path), size);
  {  // right size, another table's key in the header
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(8);
    const int first_key_byte = f.get();
    f.seekp(8);
    f.put(static_cast<char>(~first_key_byte));
  }
  const auto after_key = ColorCube::cached(table, dir_.string());
  EXPECT_FALSE(after_key->from_cache());
  EXPECT_EQ(differing(*after_key, built), 0);
}

TEST_F(ColorCubeCache, KeyFollowsTheTableAndAnEmptyFolderMeansNoCache) {
  const ColorTable a(spec_named("default.yaml")), b(spec_named("dim.yaml"));
  EXPECT_EQ(ColorCube::cache_key(a).size(), 64u);
  EXPECT_NE(ColorCube::cache_key(a), ColorCube::cache_key(b));
  EXPECT_EQ(ColorCube::cache_key(a), ColorCube::cache_key(ColorTable(spec_named("default.yaml"))));
  EXPECT_FALSE(ColorCube::cached(a, "")->from_cache());
  EXPECT_FALSE(fs::exists(dir_));
}

TEST_F(ColorCubeCache, UnwritableFolderStillGivesTheCube) {
  const ColorTable table(spec_named("default.yaml"));
  fs::create_directories(dir_.parent_path());
  std::ofstream(dir_.string()) << "a file where the folder should be";
  const auto cube = ColorCube::cached(table, (dir_ / "sub").string());
  EXPECT_FALSE(cube->from_cache());
  EXPECT_GT(cube->palette_size(), 5u);
  fs::remove(dir_);
}

TEST(ColorCubeCacheDir, FollowsTheEnvironment) {
  const auto with = [](const char* cache, const char* xdg, const char* home) {
    const auto set = [](const char* name, const char* value) {
      value ? ::setenv(name, value, 1) : ::unsetenv(name);
    };
    set("SPOTKICK_CACHE_DIR", cache);
    set("XDG_CACHE_HOME", xdg);
    set("HOME", home);
    return ColorCube::default_cache_dir();
  };
  const char* saved[3] = {std::getenv("SPOTKICK_CACHE_DIR"), std::getenv("XDG_CACHE_HOME"),
                          std::getenv("HOME")};
  const std::string keep[3] = {saved[0] ? saved[0] : "", saved[1] ? saved[1] : "",
                               saved[2] ? saved[2] : ""};
  EXPECT_EQ(with("/c", "/x", "/h"), "/c");
  EXPECT_EQ(with("off", "/x", "/h"), "");
  EXPECT_EQ(with("", "/x", "/h"), "");
  EXPECT_EQ(with(nullptr, "/x", "/h"), "/x/spotkick");
  EXPECT_EQ(with(nullptr, nullptr, "/h"), "/h/.cache/spotkick");
  EXPECT_EQ(with(nullptr, nullptr, nullptr), "");
  with(saved[0] ? keep[0].c_str() : nullptr, saved[1] ? keep[1].c_str() : nullptr,
       saved[2] ? keep[2].c_str() : nullptr);
}

}  // namespace
}  // namespace spotkick::vision
