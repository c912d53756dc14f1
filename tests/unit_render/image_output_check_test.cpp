// The -o check cgrender makes before rendering (tools/cgrender/core/image_output_check.h).
#include "core/image_output_check.h"

#include "core/image_library/image_library.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace {

using cgrender::imageOutputProblem;

std::filesystem::path tempDir() {
    std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                ("cgrender_output_check_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

TEST(ImageOutputCheck, KnownExtensionsInAWritableFolder) {
    std::string dir = tempDir().string();
    EXPECT_EQ(imageOutputProblem(dir + "/a.exr"), std::nullopt);
    EXPECT_EQ(imageOutputProblem(dir + "/a.PFM"), std::nullopt); // case does not matter
    if (std::string(cgrender::imageLibraryName()) == "OpenImageIO") {
        EXPECT_EQ(imageOutputProblem(dir + "/a.png"), std::nullopt);
    }
}

TEST(ImageOutputCheck, UnknownExtension) {
    EXPECT_EQ(imageOutputProblem("out.jpg"),
              "cannot write out.jpg: unknown image extension '.jpg' (expected .png, .exr or .pfm)");
    EXPECT_EQ(imageOutputProblem("out"),
              "cannot write out: unknown image extension '' (expected .png, .exr or .pfm)");
}

TEST(ImageOutputCheck, MissingFolderAndFolderItself) {
    std::string dir = tempDir().string();
    EXPECT_EQ(imageOutputProblem(dir + "/nosuch/a.exr"),
              "cannot write " + dir + "/nosuch/a.exr: no folder " + dir + "/nosuch");
    std::filesystem::create_directories(dir + "/folder.exr");
    EXPECT_EQ(imageOutputProblem(dir + "/folder.exr"),
              "cannot write " + dir + "/folder.exr: is a directory");
}

TEST(ImageOutputCheck, ReadOnlyFolder) {
    if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
    std::string dir = tempDir().string() + "/readonly";
    std::filesystem::create_directories(dir);
    ::chmod(dir.c_str(), 0555);
    auto problem = imageOutputProblem(dir + "/a.exr");
    ::chmod(dir.c_str(), 0755);
    ASSERT_TRUE(problem.has_value());
    EXPECT_NE(problem->find("Permission denied"), std::string::npos) << *problem;
}

} // namespace
