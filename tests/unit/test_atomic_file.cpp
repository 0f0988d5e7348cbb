// Atomic output files: the whole new file or the old one, never a part, and no temporary left behind.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

using namespace porter;
namespace fs = std::filesystem;

namespace {

class AtomicFileTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("porter_atomic_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string read(const fs::path& p) const {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    return names;
  }
  fs::path dir;
};

}  // namespace

TEST_F(AtomicFileTest, WritesExactlyTheBytes) {
  const std::string bytes("glTF\0\x01\xff\n\r\nend", 13);  // binary: NUL, CR LF, high bytes
  const std::string path = (dir / "out.glb").string();
  writeFileAtomically(path, bytes);
  EXPECT_EQ(read(path), bytes);
  writeFileAtomically(path, std::string("shorter"));  // replaces, doesn't leave the old tail
  EXPECT_EQ(read(path), "shorter");
  writeFileAtomically(path, [](std::ostream& out) { out << "streamed " << 42 << "\n"; });
  EXPECT_EQ(read(path), "streamed 42\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.glb"});
}

TEST_F(AtomicFileTest, AMissingFolderIsAClearErrorAndLeavesNothing) {
  const std::string path = (dir / "no" / "such" / "report.json").string();
  try {
    writeFileAtomically(path, std::string("{}"));
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.detail().find("does not exist"), std::string::npos) << e.what();
    EXPECT_NE(e.detail().find((dir / "no" / "such").string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "no"));
  EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFileTest, AFolderInTheWayIsAClearError) {
  fs::create_directories(dir / "path.json");
  EXPECT_THROW(writeFileAtomically((dir / "path.json").string(), std::string("[]")), Error);
  EXPECT_EQ(entries(), std::vector<std::string>{"path.json"});
  EXPECT_TRUE(fs::is_directory(dir / "path.json"));
}

TEST_F(AtomicFileTest, AnInterruptedWriteKeepsTheOldFile) {
  const std::string path = (dir / "roadmap.json").string();
  writeFileAtomically(path, std::string("old and complete\n"));
  // A writer that fails half way: the part it wrote must not replace the old file.
  EXPECT_THROW(writeFileAtomically(path,
                                   [](std::ostream& out) {
                                     out << std::string(1 << 20, 'x');  // more than a stream buffer: on disk already
                                     throw std::runtime_error("interrupted");
                                   }),
               std::runtime_error);
  EXPECT_EQ(read(path), "old and complete\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"roadmap.json"});
  // No old file: none appears.
  const std::string fresh = (dir / "path.json").string();
  EXPECT_THROW(writeFileAtomically(fresh, [](std::ostream&) { throw std::runtime_error("interrupted"); }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_EQ(entries(), std::vector<std::string>{"roadmap.json"});
}

TEST_F(AtomicFileTest, TheTemporarySitsBesideTheTargetUntilCommit) {
  const std::string path = (dir / "animation.glb").string();
  writeFileAtomically(path, std::string("old"));
  {
    AtomicFile f(path);
    EXPECT_EQ(fs::path(f.temporaryPath()).parent_path(), dir);
    f.stream() << "new";
    f.stream().flush();
    EXPECT_EQ(read(path), "old");  // written but not committed: readers still see the old file
    EXPECT_EQ(read(f.temporaryPath()), "new");
    f.commit();
    EXPECT_FALSE(fs::exists(f.temporaryPath()));
  }
  EXPECT_EQ(read(path), "new");
  {
    AtomicFile abandoned(path);
    abandoned.stream() << "never committed";
  }
  EXPECT_EQ(read(path), "new");
  EXPECT_EQ(entries(), std::vector<std::string>{"animation.glb"});
}
