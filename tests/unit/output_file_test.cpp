// base/output_file.h, the -o writer of cgc and cgrender: regular files replaced atomically
// with their mode kept, symbolic links keep pointing at a rewritten target, FIFOs and devices
// written through (never replaced), a failed write leaves the old file and no temporary.
// Devices are tested with a node of our own in a temporary folder, never /dev/null.
#include "base/output_file.h"

#include "temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

using namespace cgc;
namespace fs = std::filesystem;

namespace {

using cgc::test::TempDir;

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

mode_t modeOf(const std::string& path) {
    struct stat st {};
    ::stat(path.c_str(), &st);
    return st.st_mode & 07777;
}

TEST(OutputFile, NewFileGetsTheTextAndNoTemporaryRemains) {
    TempDir d;
    EXPECT_EQ(writeOutputFile(d / "out.vert", "#version 330\n"), std::nullopt);
    EXPECT_EQ(slurp(d / "out.vert"), "#version 330\n");
    EXPECT_EQ(d.names(), (std::vector<std::string>{"out.vert"}));
}

// A new file gets what a plain create gives: 0666 less the umask.
TEST(OutputFile, NewFileGetsTheUmaskMode) {
    TempDir d;
    mode_t old = ::umask(027);
    auto err = writeOutputFile(d / "out.vert", "x\n");
    ::umask(old);
    EXPECT_EQ(err, std::nullopt);
    EXPECT_EQ(modeOf(d / "out.vert"), 0640u);
}

// The old file is swapped out, not rewritten: another hard link to it keeps the old bytes,
// as after a rename over it.
TEST(OutputFile, ReplacingLeavesOtherHardLinksWithTheOldBytes) {
    TempDir d;
    { std::ofstream(d / "out.vert") << "old\n"; }
    ASSERT_EQ(::link((d / "out.vert").c_str(), (d / "keep.vert").c_str()), 0);
    EXPECT_EQ(writeOutputFile(d / "out.vert", "new\n"), std::nullopt);
    EXPECT_EQ(slurp(d / "out.vert"), "new\n");
    EXPECT_EQ(slurp(d / "keep.vert"), "old\n");
    EXPECT_EQ(d.names(), (std::vector<std::string>{"keep.vert", "out.vert"}));
}

TEST(OutputFile, RegularFileIsReplacedKeepingItsMode) {
    TempDir d;
    { std::ofstream(d / "out.vert") << "stale stale stale stale\n"; }
    ::chmod((d / "out.vert").c_str(), 0640);
    struct stat before {};
    ::stat((d / "out.vert").c_str(), &before);
    EXPECT_EQ(writeOutputFile(d / "out.vert", "new\n"), std::nullopt);
    EXPECT_EQ(slurp(d / "out.vert"), "new\n");
    EXPECT_EQ(modeOf(d / "out.vert"), 0640u);
    struct stat after {};
    ::stat((d / "out.vert").c_str(), &after);
    EXPECT_NE(before.st_ino, after.st_ino); // renamed over, not rewritten in place
    EXPECT_EQ(d.names(), (std::vector<std::string>{"out.vert"}));
}

// A rebuild that reproduces the output: the file is left in place (same inode, no
// temporary), only its modification time moves to now, as a replacement's would.
TEST(OutputFile, UnchangedContentOnlyUpdatesTheTime) {
    TempDir d;
    { std::ofstream(d / "out.vert") << "same\n"; }
    struct timespec old[2] = {{1000000000, 0}, {1000000000, 0}};
    ASSERT_EQ(::utimensat(AT_FDCWD, (d / "out.vert").c_str(), old, 0), 0);
    struct stat before {};
    ::stat((d / "out.vert").c_str(), &before);
    EXPECT_EQ(writeOutputFile(d / "out.vert", "same\n"), std::nullopt);
    struct stat after {};
    ::stat((d / "out.vert").c_str(), &after);
    EXPECT_EQ(slurp(d / "out.vert"), "same\n");
    EXPECT_EQ(before.st_ino, after.st_ino);
    EXPECT_GT(after.st_mtime, before.st_mtime + 1000);
    EXPECT_EQ(d.names(), (std::vector<std::string>{"out.vert"}));
    // A prefix of the old content is a change: replaced.
    EXPECT_EQ(writeOutputFile(d / "out.vert", "sam"), std::nullopt);
    EXPECT_EQ(slurp(d / "out.vert"), "sam");
}

TEST(OutputFile, SymbolicLinkStaysALinkAndItsTargetIsWritten) {
    TempDir d;
    fs::create_directories(d.path / "real");
    { std::ofstream(d / "real/out.vert") << "stale\n"; }
    ::chmod((d / "real/out.vert").c_str(), 0600);
    fs::create_symlink("real/out.vert", d.path / "link.vert");
    fs::create_symlink("link.vert", d.path / "link2.vert"); // a chain of links
    EXPECT_EQ(writeOutputFile(d / "link2.vert", "new\n"), std::nullopt);
    EXPECT_TRUE(fs::is_symlink(d.path / "link.vert"));
    EXPECT_TRUE(fs::is_symlink(d.path / "link2.vert"));
    EXPECT_EQ(slurp(d / "real/out.vert"), "new\n");
    EXPECT_EQ(modeOf(d / "real/out.vert"), 0600u);
    EXPECT_EQ(d.names(), (std::vector<std::string>{"link.vert", "link2.vert", "real"}));
}

TEST(OutputFile, DanglingLinkCreatesItsTarget) {
    TempDir d;
    fs::create_symlink(d / "made.vert", d.path / "link.vert");
    EXPECT_EQ(writeOutputFile(d / "link.vert", "new\n"), std::nullopt);
    EXPECT_TRUE(fs::is_symlink(d.path / "link.vert"));
    EXPECT_EQ(slurp(d / "made.vert"), "new\n");
}

TEST(OutputFile, FifoIsWrittenThroughNotReplaced) {
    TempDir d;
    std::string fifo = d / "out.pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string got;
    std::thread reader([&] { got = slurp(fifo); });
    EXPECT_EQ(writeOutputFile(fifo, "through the pipe\n"), std::nullopt);
    reader.join();
    EXPECT_EQ(got, "through the pipe\n");
    struct stat st {};
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    EXPECT_EQ(d.names(), (std::vector<std::string>{"out.pipe"}));
}

TEST(OutputFile, DeviceIsWrittenThroughNotReplaced) {
    TempDir d;
    std::string dev = d / "null";
    if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
        GTEST_SKIP() << "cannot create a device node here (not root)";
    fs::create_symlink(dev, d.path / "link-to-null");
    EXPECT_EQ(writeOutputFile(dev, "discarded\n"), std::nullopt);
    EXPECT_EQ(writeOutputFile(d / "link-to-null", "discarded\n"), std::nullopt);
    struct stat st {};
    ASSERT_EQ(::lstat(dev.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    EXPECT_TRUE(fs::is_symlink(d.path / "link-to-null"));
    EXPECT_EQ(d.names(), (std::vector<std::string>{"link-to-null", "null"}));
}

TEST(OutputFile, FailedWriterLeavesTheOldFileAndNoTemporary) {
    // cgrender's use: a writer given a path, with the extension kept on the temporary.
    TempDir d;
    { std::ofstream(d / "image.png") << "old image\n"; }
    std::string seen;
    auto failing = [&](const std::string& path) -> std::optional<std::string> {
        seen = path;
        std::ofstream(path) << "half";
        return std::string("encoder failed");
    };
    std::optional<std::string> err = writeOutputFile(d / "image.png", failing, ".png");
    ASSERT_TRUE(err);
    EXPECT_NE(err->find("image.png"), std::string::npos) << *err;
    EXPECT_NE(err->find("encoder failed"), std::string::npos) << *err;
    EXPECT_TRUE(seen.ends_with(".png")) << seen;
    EXPECT_NE(seen, d / "image.png");
    EXPECT_EQ(slurp(d / "image.png"), "old image\n");
    EXPECT_EQ(d.names(), (std::vector<std::string>{"image.png"}));
}

TEST(OutputFile, MissingFolderIsAnErrorNamingThePath) {
    TempDir d;
    std::optional<std::string> err = writeOutputFile(d / "no/such/out.vert", "x");
    ASSERT_TRUE(err);
    EXPECT_NE(err->find("no/such/out.vert"), std::string::npos) << *err;
}

} // namespace
