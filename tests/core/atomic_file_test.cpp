#include "contour/atomic_file.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace contour {
namespace {

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary)
{
    const auto dir = testing::scratch_dir("atomic_file");
    const std::string path = (dir / "mesh.obj").string();
    ASSERT_TRUE(write_file_atomically(path, std::string_view("first")).ok());
    ASSERT_TRUE(write_file_atomically(path, std::string_view("second version")).ok());
    Result<std::string> content = read_file(path);
    ASSERT_TRUE(content.ok());
    EXPECT_EQ(*content, "second version");
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 1);
    struct stat info {};
    ASSERT_EQ(::stat(path.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0644u);
}

TEST(AtomicFile, FailureLeavesTheOldFileIntact)
{
    const auto dir = testing::scratch_dir("atomic_file_fail");
    const Status status = write_file_atomically((dir / "missing" / "out.ply").string(), std::string_view("x"));
    EXPECT_EQ(status.code(), Errc::io);
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(AtomicFile, ReadRefusesOversizeAndDirectories)
{
    const auto dir = testing::scratch_dir("atomic_file_read");
    const std::string path = (dir / "big.csv").string();
    ASSERT_TRUE(write_file_atomically(path, std::string_view("0123456789")).ok());
    EXPECT_EQ(read_file(path, 9).status().code(), Errc::out_of_memory);
    EXPECT_TRUE(read_file(path, 10).ok());
    EXPECT_EQ(read_file(dir.string()).status().code(), Errc::io);
}

}  // namespace
}  // namespace contour
