// A file written whole or not at all (io/atomic_file.h): committed, it holds
// the text; not committed (an error on the way), the old file is untouched
// and no .partial is left; a failed write names the file and the reason.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "scratch_file.h"

namespace drumseg::io {
namespace {

namespace fs = std::filesystem;

using testing_scratch::slurp;
fs::path scratch() { return testing_scratch::scratch_dir("atomic"); }

TEST(AtomicFile, WholeOrNotAtAll) {
  const fs::path dir = scratch(), path = dir / "summary.json";
  std::ofstream(path) << "old";
  {
    AtomicFile f(path);
    f.stream() << "half of a new";
    EXPECT_EQ(slurp(path), "old") << "nothing replaces the file before commit";
  }  // an error on the way: never committed
  EXPECT_EQ(slurp(path), "old");
  EXPECT_FALSE(fs::exists(dir / "summary.json.partial"));
  write_whole_file(path, "new\n");
  EXPECT_EQ(slurp(path), "new\n");
  EXPECT_FALSE(fs::exists(dir / "summary.json.partial"));
  fs::remove_all(dir);
}

TEST(AtomicFile, AFailedWriteNamesTheFileAndTheReason) {
  try {
    write_whole_file("/nonexistent-dir/report.md", "x");
    ADD_FAILURE() << "wrote into a folder that does not exist";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot write /nonexistent-dir/report.md: No such file or directory"), std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace drumseg::io
