#include "common/sha256.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"

namespace spotkick {
namespace {

TEST(Sha256, PublishedTestVectors) {
  // FIPS 180-2 appendix B and the empty message.
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// coreutils' sha256sum: an implementation independent of OpenSSL.
std::string sha256sum(const std::string& shell) {
  FILE* p = ::popen(shell.c_str(), "r");
  if (!p) return "popen failed";
  char buf[65] = {};
  const size_t n = std::fread(buf, 1, 64, p);
  ::pclose(p);
  return std::string(buf, n);
}

TEST(Sha256, FilesAndFoldersAgreeWithSha256sum) {
  const std::string dir = ::testing::TempDir() + "/sha_folder";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/b.yaml") << "b: 2\n";
  std::ofstream(dir + "/a.yaml") << "a: 1\n";
  std::ofstream(dir + "/notes.txt") << "not a motion\n";
  std::ofstream(dir + "/big.yaml", std::ios::binary) << std::string(200000, 'x') << '\0' << "tail";
  EXPECT_EQ(sha256_file(dir + "/big.yaml"), sha256sum("sha256sum '" + dir + "/big.yaml'"));
  const std::string folder = sha256_folder(dir, ".yaml");
  EXPECT_EQ(folder, sha256sum("cd '" + dir +
                              "' && ls *.yaml | LC_ALL=C sort | xargs sha256sum | sha256sum"));
  // An edit, a rename and a new file each change the folder's digest; a .txt file does not.
  std::ofstream(dir + "/notes.txt") << "edited\n";
  EXPECT_EQ(sha256_folder(dir, ".yaml"), folder);
  std::ofstream(dir + "/a.yaml") << "a: 3\n";
  const std::string edited = sha256_folder(dir, ".yaml");
  EXPECT_NE(edited, folder);
  std::filesystem::rename(dir + "/a.yaml", dir + "/c.yaml");
  EXPECT_NE(sha256_folder(dir, ".yaml"), edited);
  EXPECT_THROW(sha256_file(dir + "/missing.yaml"), InputError);
  EXPECT_THROW(sha256_folder(dir + "/missing", ".yaml"), InputError);
}

}  // namespace
}  // namespace spotkick
